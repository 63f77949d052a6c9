#include "quaternion.h"

#include <cmath>

namespace motionlab {

namespace {

// sin(x)/x, accurate for every x (series below 1e-4, where the direct form loses bits).
double sinc(double x) {
    if (std::abs(x) < 1e-4) {
        const double x2 = x * x;
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
    }
    return std::sin(x) / x;
}

double dot(const Quat& a, const Quat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

double norm(const Quat& q) {
    return std::sqrt(dot(q, q));
}

}  // namespace

Quat canonical(const Quat& q) {
    if (q.w > 0.0) return q;
    if (q.w < 0.0) return Quat(-q.w, -q.x, -q.y, -q.z);
    // Half-turn: q and -q are equally short. Make the largest vector component positive.
    const double ax = std::abs(q.x), ay = std::abs(q.y), az = std::abs(q.z);
    const double lead = (ax >= ay && ax >= az) ? q.x : (ay >= az ? q.y : q.z);
    if (lead < 0.0) return Quat(0.0, -q.x, -q.y, -q.z);
    return Quat(0.0, q.x, q.y, q.z);
}

Quat quatFromFrame(const Vec3& I, const Vec3& J, const Vec3& K) {
    // m_rc: row r, column c of the matrix whose columns are I, J, K.
    const double m00 = I.x, m10 = I.y, m20 = I.z;
    const double m01 = J.x, m11 = J.y, m21 = J.z;
    const double m02 = K.x, m12 = K.y, m22 = K.z;
    const double trace = m00 + m11 + m22;
    Quat q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + trace);
        q = Quat(0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s);
    } else if (m00 >= m11 && m00 >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
        q = Quat((m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s);
    } else if (m11 >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
        q = Quat((m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s);
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
        q = Quat((m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s);
    }
    const double n = norm(q);
    q = Quat(q.w / n, q.x / n, q.y / n, q.z / n);
    return canonical(q);
}

void frameFromQuat(const Quat& q, Vec3& I, Vec3& J, Vec3& K) {
    const double x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;
    const double xx = q.x * x2, yy = q.y * y2, zz = q.z * z2;
    const double xy = q.x * y2, xz = q.x * z2, yz = q.y * z2;
    const double wx = q.w * x2, wy = q.w * y2, wz = q.w * z2;
    I = Vec3(1.0 - (yy + zz), xy + wz, xz - wy);
    J = Vec3(xy - wz, 1.0 - (xx + zz), yz + wx);
    K = Vec3(xz + wy, yz - wx, 1.0 - (xx + yy));
}

Vec3 rotate(const Quat& q, const Vec3& v) {
    const Vec3 u(q.x, q.y, q.z);
    const Vec3 uv = glm::cross(u, v);
    return v + 2.0 * (q.w * uv + glm::cross(u, uv));
}

Quat slerp(const Quat& q0, const Quat& q1, double u) {
    Quat b = q1;
    if (dot(q0, q1) < 0.0) b = Quat(-q1.w, -q1.x, -q1.y, -q1.z);
    const Quat diff(q0.w - b.w, q0.x - b.x, q0.y - b.y, q0.z - b.z);
    const Quat sum(q0.w + b.w, q0.x + b.x, q0.y + b.y, q0.z + b.z);
    // omega is the angle between q0 and b on the unit 3-sphere, in [0, pi/2].
    const double omega = 2.0 * std::atan2(norm(diff), norm(sum));
    const double s = sinc(omega);
    const double w0 = (1.0 - u) * sinc((1.0 - u) * omega) / s;
    const double w1 = u * sinc(u * omega) / s;
    const Quat r(w0 * q0.w + w1 * b.w, w0 * q0.x + w1 * b.x, w0 * q0.y + w1 * b.y,
                 w0 * q0.z + w1 * b.z);
    const double n = norm(r);
    return Quat(r.w / n, r.x / n, r.y / n, r.z / n);
}

double rotationAngle(const Quat& q) {
    return 2.0 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::abs(q.w));
}

bool isUnit(const Quat& q, double tol) {
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        return false;
    return std::abs(norm(q) - 1.0) <= tol;
}

}  // namespace motionlab
