#include "math/quaternion.h"

#include <cmath>

#include "math/series.h"

namespace motionlab {

namespace {

double dot(const Quat& a, const Quat& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

double norm(const Quat& q) {
    return std::sqrt(dot(q, q));
}

}  // namespace

Quat canonicalHalfTurn(const Quat& q) {
    // q and -q are equally short. Make the largest vector component positive.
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
    // Each branch divides by the largest of 4w^2, 4x^2, 4y^2, 4z^2, so nothing cancels badly.
    Quat q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + trace), r = 1.0 / s;
        q = Quat(0.25 * s, (m21 - m12) * r, (m02 - m20) * r, (m10 - m01) * r);
    } else if (m00 >= m11 && m00 >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22), r = 1.0 / s;
        q = Quat((m21 - m12) * r, 0.25 * s, (m01 + m10) * r, (m02 + m20) * r);
    } else if (m11 >= m22) {
        const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22), r = 1.0 / s;
        q = Quat((m02 - m20) * r, (m01 + m10) * r, 0.25 * s, (m12 + m21) * r);
    } else {
        const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11), r = 1.0 / s;
        q = Quat((m10 - m01) * r, (m02 + m20) * r, (m12 + m21) * r, 0.25 * s);
    }
    // Renormalise: the frame may be orthonormal only to rounding.
    const double n = 1.0 / norm(q);
    q = Quat(q.w * n, q.x * n, q.y * n, q.z * n);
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

SlerpArc makeSlerpArc(const Quat& q0, const Quat& q1) {
    SlerpArc arc;
    arc.q0 = q0;
    arc.q1 = dot(q0, q1) < 0.0 ? Quat(-q1.w, -q1.x, -q1.y, -q1.z) : q1;
    const Quat& b = arc.q1;
    const Quat diff(q0.w - b.w, q0.x - b.x, q0.y - b.y, q0.z - b.z);
    const Quat sum(q0.w + b.w, q0.x + b.x, q0.y + b.y, q0.z + b.z);
    arc.omega = 2.0 * std::atan2(norm(diff), norm(sum));
    arc.sincOmega = detail::sinc(arc.omega);
    return arc;
}

Quat SlerpArc::at(double u) const {
    // sin((1-u) omega) / sin(omega) and sin(u omega) / sin(omega), through sinc.
    const double w0 = (1.0 - u) * detail::sinc((1.0 - u) * omega) / sincOmega;
    const double w1 = u * detail::sinc(u * omega) / sincOmega;
    const Quat r(w0 * q0.w + w1 * q1.w, w0 * q0.x + w1 * q1.x, w0 * q0.y + w1 * q1.y,
                 w0 * q0.z + w1 * q1.z);
    const double n = norm(r);
    return Quat(r.w / n, r.x / n, r.y / n, r.z / n);
}

Quat slerp(const Quat& q0, const Quat& q1, double u) {
    return makeSlerpArc(q0, q1).at(u);
}

Quat quatFromEuler(const Vec3& e) {
    const Quat qx(std::cos(0.5 * e.x), std::sin(0.5 * e.x), 0.0, 0.0);
    const Quat qy(std::cos(0.5 * e.y), 0.0, std::sin(0.5 * e.y), 0.0);
    const Quat qz(std::cos(0.5 * e.z), 0.0, 0.0, std::sin(0.5 * e.z));
    return qz * qy * qx;
}

Vec3 eulerFromQuat(const Quat& q) {
    // R = Rz Ry Rx: R20 = -sin(y), R21 = cos(y) sin(x), R22 = cos(y) cos(x),
    // R10 = cos(y) sin(z), R00 = cos(y) cos(z).
    Vec3 I, J, K;
    frameFromQuat(q, I, J, K);
    const double r20 = I.z, r21 = J.z, r22 = K.z, r10 = I.y, r00 = I.x;
    const double cy = std::sqrt(r21 * r21 + r22 * r22);
    if (cy < 1e-12) {
        // Gimbal lock: x and z turn about the same axis; give it all to z.
        const double y = r20 < 0.0 ? 0.5 * kPi : -0.5 * kPi;
        const double r01 = J.x, r11 = J.y;
        return Vec3(0.0, y, std::atan2(-r01, r11));
    }
    return Vec3(std::atan2(r21, r22), std::atan2(-r20, cy), std::atan2(r10, r00));
}

bool isUnit(const Quat& q, double tol) {
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        return false;
    return std::abs(norm(q) - 1.0) <= tol;
}

}  // namespace motionlab
