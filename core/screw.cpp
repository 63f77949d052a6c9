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

bool samePose(const Pose& a, const Pose& b) {
    return a.O == b.O && a.I == b.I && a.J == b.J && a.K == b.K;
}

Screw buildScrew(const Pose& start, const Pose& end, const Vec3* preferredAxis) {
    if (samePose(start, end)) {
        // Exactly the identity: E S^-1 would carry rounding noise, so do not compute it.
        Screw s;
        s.start = start;
        s.omega = s.v = Vec3(0.0);
        s.axisDirection = Vec3(0.0, 0.0, 1.0);
        s.axisPoint = Vec3(start.O.x, start.O.y, 0.0);
        return s;
    }
    // Relative motion D = E S^-1 = (R, tau). Column c of R is E's frame applied to row c of S's.
    Pose d;
    d.I = end.transformVector(Vec3(start.I.x, start.J.x, start.K.x));
    d.J = end.transformVector(Vec3(start.I.y, start.J.y, start.K.y));
    d.K = end.transformVector(Vec3(start.I.z, start.J.z, start.K.z));
    const Vec3 tau = end.O - d.transformVector(start.O);

    const Quat q = quatFromFrame(d.I, d.J, d.K);  // w >= 0: the short way
    Vec3 u(q.x, q.y, q.z);
    double w = q.w;
    if (preferredAxis && w <= kHalfTurnW && glm::dot(u, *preferredAxis) < 0.0) {
        u = -u;  // -q is the same rotation; |w| keeps the angle at pi within rounding
    }
    const double sinHalf = glm::length(u);
    const double half = std::atan2(sinHalf, w);

    Screw s;
    s.start = start;
    s.angle = 2.0 * half;
    // angle / sinHalf tends to 2 as the angle vanishes; atan2 keeps the ratio exact there.
    s.omega = u * (sinHalf > 0.0 ? s.angle / sinHalf : 2.0);
    // v = V(omega)^-1 tau, with V^-1 = I - [omega]x / 2 + c(angle) [omega]x^2.
    const Vec3 wt = glm::cross(s.omega, tau);
    const double cotHalf = sinHalf > 0.0 ? w / sinHalf : 0.0;  // unused when sinHalf == 0
    s.v = tau - 0.5 * wt + detail::logCoefficient(s.angle, cotHalf) * glm::cross(s.omega, wt);

    if (sinHalf > 0.0) {
        s.axisDirection = u / sinHalf;
    } else if (const double tauLength = glm::length(tau); tauLength > 0.0) {
        s.axisDirection = tau / tauLength;
    } else {
        s.axisDirection = Vec3(0.0, 0.0, 1.0);
    }
    s.distance = glm::dot(tau, s.axisDirection);

    // Q = (tau_perp + cot(b/2) K x tau_perp) / 2 solves (I - R) Q = tau_perp (screw-math.md 1).
    bool haveAxisPoint = false;
    if (sinHalf > 0.0) {
        const Vec3 tauPerp = tau - s.distance * s.axisDirection;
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
    const double phi = t * angle;
    const double sh = std::sin(0.5 * phi), ch = std::cos(0.5 * phi);
    const double sinPhi = 2.0 * sh * ch;
    const double cosPhi = 1.0 - 2.0 * sh * sh;
    // exp(t xi): R = cos(phi) I + a [omega]x + b omega omega^T,
    //            tau = t v + b (omega x v) + c omega x (omega x v), with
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
