// Shared helpers for the core tests: seeded random poses, the distance between two rotations,
// and independent reference computations (matrix exponential series, dual-quaternion ScLERP)
// that share no code with core/.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "math/pose.h"
#include "math/types.h"

namespace motionlab::test {

// Uniform doubles from a seeded engine, mapped by hand so results match on every platform.
class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo, double hi) {
        const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
        return lo + (hi - lo) * unit;
    }
    Vec3 vec(double lo, double hi) {
        return Vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi));
    }
    // A uniformly distributed unit quaternion (Shoemake's method).
    Quat quat() {
        const double u1 = uniform(0, 1), u2 = uniform(0, 2 * kPi), u3 = uniform(0, 2 * kPi);
        const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
        return Quat(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
    }
    Vec3 unitVec() {
        for (;;) {
            const Vec3 v = vec(-1, 1);
            const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            if (n > 0.1 && n <= 1.0) return v / n;
        }
    }
    Pose pose(double extent = 10.0) {
        return Pose::fromPositionRotation(vec(-extent, extent), quat());
    }

  private:
    std::mt19937_64 engine_;
};

// The unit quaternion of a rotation by angle about axis (any length but zero).
inline Quat axisAngle(const Vec3& axis, double angle) {
    const Vec3 k = glm::normalize(axis);
    const double s = std::sin(angle / 2);
    return Quat(std::cos(angle / 2), s * k.x, s * k.y, s * k.z);
}

// The rigid motion "rotate by angle about the line (point, axis), then move distance along it":
// the displacement of a screw with that axis, angle and distance.
inline Pose screwDisplacement(const Vec3& point, const Vec3& axis, double angle,
                              double distance = 0.0) {
    Pose d = Pose::fromPositionRotation(Vec3(0), axisAngle(axis, angle));
    d.O = point - d.transformVector(point) + distance * glm::normalize(axis);
    return d;
}

// The distance between two rotations as quaternions, whichever sign each has: the 1-norm of
// a - b or of a + b, the smaller.
inline double quatDistance(const Quat& a, const Quat& b) {
    // Same rotation up to sign.
    const double plus =
        std::abs(a.w - b.w) + std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
    const double minus =
        std::abs(a.w + b.w) + std::abs(a.x + b.x) + std::abs(a.y + b.y) + std::abs(a.z + b.z);
    return std::min(plus, minus);
}

// Largest absolute difference between the origins and the frame axes of a and b, with the
// origin difference divided by scale (so it can be used as a relative error).
inline double poseDistance(const Pose& a, const Pose& b, double scale = 1.0) {
    double d = glm::length(a.O - b.O) / scale;
    d = std::max(d, glm::length(a.I - b.I));
    d = std::max(d, glm::length(a.J - b.J));
    d = std::max(d, glm::length(a.K - b.K));
    return d;
}

// Rotation angle in [0, pi] of a unit quaternion, 2 atan2(|v|, |w|).
inline double rotationAngle(const Quat& q) {
    return 2.0 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), std::abs(q.w));
}

// A 4x4 homogeneous matrix, row-major, for the independent reference computations.
using Mat4 = std::array<std::array<double, 4>, 4>;

inline Mat4 matMul(const Mat4& a, const Mat4& b) {
    Mat4 r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                r[i][j] += a[i][k] * b[k][j];
    return r;
}

inline Mat4 toMat4(const Pose& p) {
    Mat4 m{};
    const Vec3 cols[4] = {p.I, p.J, p.K, p.O};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            m[r][c] = cols[c][r];
    m[3][3] = 1.0;
    return m;
}

inline Pose fromMat4(const Mat4& m) {
    Pose p;
    p.I = Vec3(m[0][0], m[1][0], m[2][0]);
    p.J = Vec3(m[0][1], m[1][1], m[2][1]);
    p.K = Vec3(m[0][2], m[1][2], m[2][2]);
    p.O = Vec3(m[0][3], m[1][3], m[2][3]);
    return p;
}

// exp of the se(3) element (omega, v) by scaling and squaring of its Taylor series: an
// independent check of the closed-form exponential (no trigonometry at all).
inline Pose expSeries(const Vec3& omega, const Vec3& v) {
    Mat4 x{};
    x[0][1] = -omega.z;
    x[0][2] = omega.y;
    x[1][0] = omega.z;
    x[1][2] = -omega.x;
    x[2][0] = -omega.y;
    x[2][1] = omega.x;
    x[0][3] = v.x;
    x[1][3] = v.y;
    x[2][3] = v.z;
    const int squarings = 12;
    const double scale = std::ldexp(1.0, -squarings);
    for (auto& row : x)
        for (double& e : row)
            e *= scale;
    Mat4 sum{}, term{};
    for (int i = 0; i < 4; ++i)
        sum[i][i] = term[i][i] = 1.0;
    for (int n = 1; n <= 20; ++n) {
        term = matMul(term, x);
        for (auto& row : term)
            for (double& e : row)
                e /= n;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                sum[i][j] += term[i][j];
    }
    for (int s = 0; s < squarings; ++s)
        sum = matMul(sum, sum);
    return fromMat4(sum);
}

// Dual numbers and dual quaternions, written out here for the ScLERP cross-check
// (Kavan et al., "Geometric skinning with approximate dual quaternion blending", 2008).
struct Q4 {
    double w, x, y, z;
};
inline Q4 operator*(const Q4& a, const Q4& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Q4 operator+(const Q4& a, const Q4& b) {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Q4 operator*(double s, const Q4& a) {
    return {s * a.w, s * a.x, s * a.y, s * a.z};
}
inline Q4 conj(const Q4& a) {
    return {a.w, -a.x, -a.y, -a.z};
}

struct DualQuat {
    Q4 real, dual;
};
inline DualQuat operator*(const DualQuat& a, const DualQuat& b) {
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}
inline DualQuat conj(const DualQuat& a) {
    return {conj(a.real), conj(a.dual)};
}

// Rotation quaternion from a frame by the trace method on the largest diagonal element,
// written independently of core's quatFromFrame.
inline Q4 quatOf(const Pose& p) {
    const double m[3][3] = {{p.I.x, p.J.x, p.K.x}, {p.I.y, p.J.y, p.K.y}, {p.I.z, p.J.z, p.K.z}};
    const double w = std::sqrt(std::max(0.0, 1 + m[0][0] + m[1][1] + m[2][2])) / 2;
    double x = std::sqrt(std::max(0.0, 1 + m[0][0] - m[1][1] - m[2][2])) / 2;
    double y = std::sqrt(std::max(0.0, 1 - m[0][0] + m[1][1] - m[2][2])) / 2;
    double z = std::sqrt(std::max(0.0, 1 - m[0][0] - m[1][1] + m[2][2])) / 2;
    x = std::copysign(x, m[2][1] - m[1][2]);
    y = std::copysign(y, m[0][2] - m[2][0]);
    z = std::copysign(z, m[1][0] - m[0][1]);
    return {w, x, y, z};
}

inline DualQuat toDualQuat(const Pose& p) {
    const Q4 r = quatOf(p);
    return {r, 0.5 * (Q4{0, p.O.x, p.O.y, p.O.z} * r)};
}

inline Pose fromDualQuat(const DualQuat& d) {
    const Q4& q = d.real;
    const Q4 t = 2.0 * (d.dual * conj(q));
    Pose p;
    const auto rot = [&](const Q4& v) {
        const Q4 r = q * v * conj(q);
        return Vec3(r.x, r.y, r.z);
    };
    p.I = rot({0, 1, 0, 0});
    p.J = rot({0, 0, 1, 0});
    p.K = rot({0, 0, 0, 1});
    p.O = Vec3(t.x, t.y, t.z);
    return p;
}

// ScLERP: dq0 (dq0* dq1)^t, the power taken through the dual angle and dual axis of the unit
// dual quaternion. Valid away from zero rotation (it divides by sin(theta/2)).
inline Pose scLerp(const Pose& a, const Pose& b, double t) {
    const DualQuat d0 = toDualQuat(a);
    DualQuat rel = conj(d0) * toDualQuat(b);
    if (rel.real.w < 0) rel = {-1.0 * rel.real, -1.0 * rel.dual};
    const Q4& r = rel.real;
    const Q4& e = rel.dual;
    const double sinHalf = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    const double theta = 2 * std::atan2(sinHalf, r.w);
    const Vec3 l = Vec3(r.x, r.y, r.z) / sinHalf;
    const double dist = -2 * e.w / sinHalf;
    const Vec3 m = (Vec3(e.x, e.y, e.z) - l * (dist / 2 * r.w)) / sinHalf;
    const double ht = t * theta / 2, hd = t * dist / 2;
    const double c = std::cos(ht), s = std::sin(ht);
    const Q4 real{c, s * l.x, s * l.y, s * l.z};
    const Vec3 dv = s * m + hd * c * l;
    const Q4 dual{-hd * s, dv.x, dv.y, dv.z};
    return fromDualQuat(d0 * DualQuat{real, dual});
}

}  // namespace motionlab::test
