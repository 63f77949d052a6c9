#include "screw.h"

#include <cmath>
#include <limits>

#include "motion_math.h"
#include "quaternion.h"

namespace motionlab {

namespace {

// |w| at or below this is a half-turn within rounding: q and -q are equally short.
constexpr double kHalfTurnW = 1e-15;

bool finite(const Vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The relative motion D = E S^-1, as its rotation quaternion (w >= 0: the short way) and
// its translation.
struct RelativeMotion {
    Quat q;
    Vec3 tau;
};

RelativeMotion relativeMotion(const Pose& start, const Pose& end) {
    // Column c of R = R_E R_S^T is E's frame applied to row c of S's.
    Pose d;
    d.I = end.transformVector(Vec3(start.I.x, start.J.x, start.K.x));
    d.J = end.transformVector(Vec3(start.I.y, start.J.y, start.K.y));
    d.K = end.transformVector(Vec3(start.I.z, start.J.z, start.K.z));
    return RelativeMotion{quatFromFrame(d.I, d.J, d.K), end.O - d.transformVector(start.O)};
}

// The twist (omega, v) = log D, with angle = |omega| in [0, pi].
struct TwistLog {
    Vec3 omega;
    Vec3 v;
    double angle = 0.0;
    double sinHalf = 0.0;  // |q.xyz|
};

TwistLog twistLog(const Vec3& u, double w, const Vec3& tau) {
    TwistLog log;
    log.sinHalf = glm::length(u);
    log.angle = 2.0 * std::atan2(log.sinHalf, w);
    // angle / sinHalf tends to 2 as the angle vanishes; atan2 keeps the ratio exact there.
    log.omega = u * (log.sinHalf > 0.0 ? log.angle / log.sinHalf : 2.0);
    // v = V(omega)^-1 tau, with V^-1 = I - [omega]x / 2 + c(angle) [omega]x^2. cot(angle/2) is
    // w / sinHalf (unused when sinHalf == 0, where c takes its series).
    const Vec3 wt = glm::cross(log.omega, tau);
    const double cotHalf = log.sinHalf > 0.0 ? w / log.sinHalf : 0.0;
    log.v = tau - 0.5 * wt + detail::logCoefficient(log.angle, cotHalf) * glm::cross(log.omega, wt);
    return log;
}

// exp(t (omega, v)) as a pose; angle = |omega|.
Pose twistExp(const Vec3& omega, const Vec3& v, double angle, double t) {
    const double phi = t * angle;
    const double sh = std::sin(0.5 * phi), ch = std::cos(0.5 * phi);
    const double sinPhi = 2.0 * sh * ch;
    const double cosPhi = 1.0 - 2.0 * sh * sh;
    // R = cos(phi) I + a [omega]x + b omega omega^T,
    // tau = t v + b (omega x v) + c omega x (omega x v), with
    // a = t sin(phi)/phi, b = t^2 (1 - cos phi)/phi^2, c = t^3 (phi - sin phi)/phi^3.
    const double halfSinc = detail::sinc(0.5 * phi, sh);
    const double a = t * detail::sinc(phi, sinPhi);
    const double b = 0.5 * t * t * halfSinc * halfSinc;
    const double c = t * t * t * detail::xMinusSinOverX3(phi, sinPhi);

    const Vec3& w = omega;
    Pose d;
    d.I = Vec3(cosPhi + b * w.x * w.x, a * w.z + b * w.y * w.x, -a * w.y + b * w.z * w.x);
    d.J = Vec3(-a * w.z + b * w.x * w.y, cosPhi + b * w.y * w.y, a * w.x + b * w.z * w.y);
    d.K = Vec3(a * w.y + b * w.x * w.z, -a * w.x + b * w.y * w.z, cosPhi + b * w.z * w.z);
    const Vec3 wv = glm::cross(w, v);
    d.O = t * v + b * wv + c * glm::cross(w, wv);
    return d;
}

// Replaces D = (q, tau) by its square root exp(log(D) / 2): the rotation by half the angle
// about the same axis, and the translation x with (I + R_half) x = tau, which is
// (tau - tan(angle/4) K x tau) / 2. q.w >= 0 on entry; no trigonometry.
void halve(Quat& q, Vec3& tau) {
    const double w1 = 1.0 + q.w;
    const double n = std::sqrt(w1 * w1 + q.x * q.x + q.y * q.y + q.z * q.z);
    q = Quat(w1 / n, q.x / n, q.y / n, q.z / n);
    const Vec3 tanQuarterAxis = Vec3(q.x, q.y, q.z) / q.w;  // q.w >= cos(pi/4) here
    tau = 0.5 * (tau - glm::cross(tanQuarterAxis, tau));
}

Pose applyMotion(const Quat& q, const Vec3& tau, const Pose& pose) {
    Pose d;
    frameFromQuat(q, d.I, d.J, d.K);
    d.O = tau;
    return d * pose;
}

Screw buildScrew(const Pose& start, const Pose& end, const Vec3* preferredAxis) {
    Screw s;
    s.start = start;
    if (start == end) {
        // Exactly the identity: E S^-1 would carry rounding noise, so do not compute it.
        s.omega = s.v = Vec3(0.0);
        s.axisDirection = Vec3(0.0, 0.0, 1.0);
        s.axisPoint = Vec3(start.O.x, start.O.y, 0.0);
        return s;
    }
    const RelativeMotion d = relativeMotion(start, end);
    const Vec3& tau = d.tau;
    Vec3 u(d.q.x, d.q.y, d.q.z);
    const double w = d.q.w;
    if (preferredAxis && w <= kHalfTurnW && glm::dot(u, *preferredAxis) < 0.0) {
        u = -u;  // -q is the same rotation; |w| keeps the angle at pi within rounding
    }
    const TwistLog log = twistLog(u, w, tau);
    s.omega = log.omega;
    s.v = log.v;
    s.angle = log.angle;

    if (log.sinHalf > 0.0) {
        s.axisDirection = u / log.sinHalf;
    } else if (const double tauLength = glm::length(tau); tauLength > 0.0) {
        s.axisDirection = tau / tauLength;
    } else {
        s.axisDirection = Vec3(0.0, 0.0, 1.0);
    }
    s.distance = glm::dot(tau, s.axisDirection);

    // Q = (tau_perp + cot(b/2) K x tau_perp) / 2 solves (I - R) Q = tau_perp (screw-math.md 1).
    bool haveAxisPoint = false;
    if (log.sinHalf > 0.0) {
        const Vec3 tauPerp = tau - s.distance * s.axisDirection;
        const double cotHalf = w / log.sinHalf;
        s.axisPoint = 0.5 * (tauPerp + cotHalf * glm::cross(s.axisDirection, tauPerp));
        haveAxisPoint = finite(s.axisPoint);
    }
    if (!haveAxisPoint) {
        // No rotation: every line along the translation is an axis; take the one through S.
        s.axisPoint = start.O - glm::dot(start.O, s.axisDirection) * s.axisDirection;
    }
    return s;
}

}  // namespace

Screw makeScrew(const Pose& start, const Pose& end) {
    return buildScrew(start, end, nullptr);
}

Screw makeScrew(const Pose& start, const Pose& end, const Vec3& preferredAxis) {
    return buildScrew(start, end, &preferredAxis);
}

Pose Screw::displacement(double t) const {
    return twistExp(omega, v, angle, t);
}

Pose Screw::evaluate(double t) const {
    return displacement(t) * start;
}

Vec3 Screw::movePoint(const Vec3& p, double t) const {
    return displacement(t).transformPoint(p);
}

double Screw::pitch() const {
    if (angle > 0.0) return distance / angle;
    if (distance == 0.0) return 0.0;
    return std::copysign(std::numeric_limits<double>::infinity(), distance);
}

Pose screwBlend(const Pose& a, double t, const Pose& b) {
    if (t == 0.0 || a == b) return a;
    if (t == 1.0) return b;
    RelativeMotion d = relativeMotion(a, b);
    if (t == -1.0) {
        // D^-1 = (q*, -R^T tau).
        const Quat inverse(d.q.w, -d.q.x, -d.q.y, -d.q.z);
        return applyMotion(inverse, -rotate(inverse, d.tau), a);
    }
    // Dyadic parameters are exact square roots of D: S(a, 9/8, b) = D^(1/8) b.
    int halvings = 0;
    const Pose* base = &a;
    if (t == 0.5) {
        halvings = 1;
    } else if (t == 0.25) {
        halvings = 2;
    } else if (t == 0.125) {
        halvings = 3;
    } else if (t == 1.125) {
        halvings = 3;
        base = &b;
    }
    if (halvings > 0) {
        for (int i = 0; i < halvings; ++i)
            halve(d.q, d.tau);
        return applyMotion(d.q, d.tau, *base);
    }
    const TwistLog log = twistLog(Vec3(d.q.x, d.q.y, d.q.z), d.q.w, d.tau);
    return twistExp(log.omega, log.v, log.angle, t) * a;
}

void sampleHelix(const Screw& screw, const Vec3& p, double t0, double t1, std::span<Vec3> out) {
    const std::size_t n = out.size();
    if (n == 0) return;
    if (n == 1) {
        out[0] = screw.movePoint(p, t0);
        return;
    }
    const double step = (t1 - t0) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = (i + 1 == n) ? t1 : t0 + step * static_cast<double>(i);
        out[i] = screw.movePoint(p, t);
    }
}

}  // namespace motionlab
