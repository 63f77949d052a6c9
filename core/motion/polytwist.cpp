#include "motion/polytwist.h"

#include <algorithm>
#include <cmath>

#include "math/series.h"

namespace motionlab {

namespace {

Vec2 rotate(const Vec2& p, double a) {
    const double c = std::cos(a), s = std::sin(a);
    return Vec2(c * p.x - s * p.y, s * p.x + c * p.y);
}

Vec2 perp(const Vec2& p) {
    return Vec2(-p.y, p.x);
}

// a wrapped to (-pi, pi].
double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

// Translation of exp(t (angle, v)): with z = e^{i phi/2} sinc(phi/2) the SE(2) "V" factor.
Vec2 twistTranslation(const Vec2& v, double angle, double t) {
    const double phi = t * angle;
    return t * detail::sinc(0.5 * phi) * rotate(v, 0.5 * phi);
}

}  // namespace

Vec2 Pose2::transformPoint(const Vec2& local) const {
    return O + rotate(local, heading);
}

Twist makeTwist(const Pose2& start, const Pose2& end) {
    Twist w;
    w.start = start;
    w.angle = wrapAngle(end.heading - start.heading);
    const Vec2 tau = end.O - rotate(start.O, w.angle);
    // V(angle)^-1 tau = e^{-i angle/2} tau / sinc(angle/2).
    w.v = rotate(tau, -0.5 * w.angle) / detail::sinc(0.5 * w.angle);
    // (1 - e^{i angle}) c = tau  =>  c = i e^{-i angle/2} tau / (2 sin(angle/2)).
    const double s = std::sin(0.5 * w.angle);
    w.center = w.angle != 0.0 ? perp(rotate(tau, -0.5 * w.angle)) / (2.0 * s) : start.O;
    return w;
}

Pose2 Twist::evaluate(double t) const {
    Pose2 p;
    p.heading = start.heading + t * angle;
    p.O = movePoint(start.O, t);
    return p;
}

Vec2 Twist::movePoint(const Vec2& p, double t) const {
    return rotate(p, t * angle) + twistTranslation(v, angle, t);
}

Polytwist::Polytwist(std::span<const Pose2> keyPoses, bool closed)
    : keyPoses_(keyPoses.begin(), keyPoses.end()), closed_(closed) {
    const std::size_t n = keyPoses_.size();
    if (n < 2) return;
    const std::size_t m = closed ? n : n - 1;
    twists_.reserve(m);
    for (std::size_t k = 0; k < m; ++k)
        twists_.push_back(makeTwist(keyPoses_[k], keyPoses_[(k + 1) % n]));
}

Pose2 Polytwist::evaluate(double u) const {
    if (twists_.empty()) return keyPoses_.empty() ? Pose2{} : keyPoses_.front();
    const double m = static_cast<double>(twists_.size());
    if (std::isnan(u)) u = 0.0;
    u = closed_ ? u - std::floor(u) : std::clamp(u, 0.0, 1.0);
    const double k = std::min(std::floor(u * m), m - 1.0);
    return twists_[static_cast<std::size_t>(k)].evaluate(u * m - k);
}

}  // namespace motionlab
