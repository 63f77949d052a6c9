#include "math/rigid.h"

#include <cmath>
#include <optional>

#include "math/quaternion.h"
#include "math/se3.h"

namespace motionlab {

namespace {

Quat multiply(const Quat& a, const Quat& b) {
    return Quat(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
                a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

Quat conjugate(const Quat& q) {
    return Quat(q.w, -q.x, -q.y, -q.z);
}

// D = (q, tau) applied after a.
Rigid applyAfter(const Quat& q, const Vec3& tau, const Rigid& a) {
    return Rigid{multiply(q, a.q), rotate(q, a.t) + tau};
}

// D^t for t = k/16 with |t| <= 8, by square roots and products (no trigonometry), or nothing
// for other t. d.q.w >= 0. Powers of D commute, so the order of the factors does not matter.
std::optional<Rigid> dyadicPower(Rigid d, double t) {
    if (!(std::abs(t) <= 8.0)) return std::nullopt;
    const double sixteenths = t * 16.0;
    long k = static_cast<long>(sixteenths);  // in range: |t| <= 8
    if (static_cast<double>(k) != sixteenths) return std::nullopt;
    if (k < 0) {
        d.q = conjugate(d.q);  // still w >= 0
        d.t = -rotate(d.q, d.t);
        k = -k;
    }
    Rigid power;  // the identity until the first factor
    bool identity = true;
    const auto multiplyBy = [&](const Rigid& factor) {
        power = identity ? factor : power * factor;
        identity = false;
    };
    for (long whole = k >> 4; whole > 0; --whole)
        multiplyBy(d);
    for (long bit = 8, fraction = k & 15; fraction != 0; bit >>= 1) {
        detail::halve(d.q, d.t);
        if (fraction & bit) {
            multiplyBy(d);
            fraction &= ~bit;
        }
    }
    return power;
}

}  // namespace

Rigid Rigid::fromPose(const Pose& pose) {
    return Rigid{pose.rotation(), pose.O};
}

Pose Rigid::toPose() const {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    Pose p;
    frameFromQuat(Quat(q.w / n, q.x / n, q.y / n, q.z / n), p.I, p.J, p.K);
    p.O = t;
    return p;
}

Rigid operator*(const Rigid& a, const Rigid& b) {
    return applyAfter(a.q, a.t, b);
}

Rigid screwBlend(const Rigid& a, double t, const Rigid& b) {
    if (t == 0.0 || a == b) return a;
    if (t == 1.0) return b;
    // D = b a^-1, the short way (the same sign rule as quatFromFrame).
    const Quat q = canonical(multiply(b.q, conjugate(a.q)));
    const Vec3 tau = b.t - rotate(q, a.t);
    // D^t a, or D^(t-1) b when b is the nearer end: fewer factors, and the nearer pose itself
    // in the product.
    const bool fromEnd = t > 0.5;
    if (const std::optional<Rigid> power = dyadicPower(Rigid{q, tau}, fromEnd ? t - 1.0 : t)) {
        return *power * (fromEnd ? b : a);
    }
    const detail::TwistLog log = detail::twistLog(Vec3(q.x, q.y, q.z), q.w, tau);
    const detail::ExpCoefficients k = detail::expCoefficients(log.angle, t);
    const Quat qt(k.cosHalfPhi, k.halfRotation * log.omega.x, k.halfRotation * log.omega.y,
                  k.halfRotation * log.omega.z);
    return applyAfter(qt, detail::expTranslation(k, log.omega, log.v, t), a);
}

Rigid decoupledBlend(const Rigid& a, double t, const Rigid& b) {
    return Rigid{slerp(a.q, b.q, t), a.t + t * (b.t - a.t)};
}

}  // namespace motionlab
