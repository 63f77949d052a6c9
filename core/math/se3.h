// The logarithm and exponential of rigid motions through twists, shared by Screw (which
// evaluates as a rotation matrix) and Rigid (which evaluates as a quaternion). Internal to
// core/: callers use Screw, screwBlend and Rigid.
#pragma once

#include <cmath>

#include "math/series.h"
#include "math/types.h"

namespace motionlab::detail {

// The twist (omega, v) = log D of the rigid motion D = (q, tau), with q.w >= 0 (the short way).
struct TwistLog {
    Vec3 omega{0.0};       // rotation vector: angle * unit axis
    Vec3 v{0.0};           // translational part, so that exp(t (omega, v)) moves x to
                           // R(t) x + t v + ... (spatial twist: velocity of x is omega x x + v)
    double angle = 0.0;    // |omega| in [0, pi]
    double sinHalf = 0.0;  // |q.xyz| = sin(angle / 2)
};

// u = q.xyz, w = q.w >= 0, tau the translation. Angle from atan2, never acos.
inline TwistLog twistLog(const Vec3& u, double w, const Vec3& tau) {
    TwistLog log;
    log.sinHalf = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
    log.angle = 2.0 * std::atan2(log.sinHalf, w);
    // angle / sinHalf tends to 2 as the angle vanishes; atan2 keeps the ratio exact there.
    log.omega = u * (log.sinHalf > 0.0 ? log.angle / log.sinHalf : 2.0);
    // v = V(omega)^-1 tau, V^-1 = I - [omega]x / 2 + c(angle) [omega]x^2, with cot(angle/2) =
    // w / sinHalf (unused when sinHalf == 0, where c takes its series).
    const Vec3 wt = glm::cross(log.omega, tau);
    const double cotHalf = log.sinHalf > 0.0 ? w / log.sinHalf : 0.0;
    log.v = tau - 0.5 * wt + logCoefficient(log.angle, cotHalf) * glm::cross(log.omega, wt);
    return log;
}

// The scalar factors of exp(t (omega, v)) for |omega| = angle, phi = t angle:
//   R = cosPhi I + a [omega]x + b omega omega^T        (rotation matrix)
//   q = (cosHalfPhi, halfRotation * omega)              (rotation quaternion)
//   tau = t v + b (omega x v) + c omega x (omega x v)   (translation)
// with a = t sin(phi)/phi, b = t^2 (1 - cos phi)/phi^2, c = t^3 (phi - sin phi)/phi^3 and
// halfRotation = sin(phi/2) / angle, each accurate for every angle including 0. One sincos.
struct ExpCoefficients {
    double cosHalfPhi, halfRotation, cosPhi, a, b, c;
};

inline ExpCoefficients expCoefficients(double angle, double t) {
    const double phi = t * angle;
    const double sh = std::sin(0.5 * phi), ch = std::cos(0.5 * phi);
    const double sinPhi = 2.0 * sh * ch;
    const double halfSinc = sinc(0.5 * phi, sh);
    ExpCoefficients k;
    k.cosHalfPhi = ch;
    k.halfRotation = 0.5 * t * halfSinc;
    k.cosPhi = 1.0 - 2.0 * sh * sh;
    k.a = t * sinc(phi, sinPhi);
    k.b = 0.5 * t * t * halfSinc * halfSinc;
    k.c = t * t * t * xMinusSinOverX3(phi, sinPhi);
    return k;
}

inline Vec3 expTranslation(const ExpCoefficients& k, const Vec3& omega, const Vec3& v, double t) {
    const Vec3 wv = glm::cross(omega, v);
    return t * v + k.b * wv + k.c * glm::cross(omega, wv);
}

// Replaces D = (q, tau) by its square root exp(log(D) / 2): the rotation by half the angle
// about the same axis, and the translation x with (I + R_half) x = tau, which is
// (tau - tan(angle/4) K x tau) / 2. Requires q.w >= 0; no trigonometry.
inline void halve(Quat& q, Vec3& tau) {
    // (1 + w, xyz) points at the half rotation; tan(angle/4) K = xyz / (1 + w), with 1 + w >= 1.
    const double w1 = 1.0 + q.w;
    const Vec3 u(q.x, q.y, q.z);
    const Vec3 tanQuarterAxis = u * (1.0 / w1);
    tau = 0.5 * (tau - glm::cross(tanQuarterAxis, tau));
    const double r = 1.0 / std::sqrt(w1 * w1 + glm::dot(u, u));
    q = Quat(w1 * r, u.x * r, u.y * r, u.z * r);
}

}  // namespace motionlab::detail
