// The edge-edge coplanarity function under a screw and its bounds (contact_detail.h).
#include <cmath>

#include "geometry/contact_detail.h"

namespace motionlab::detail {

EdgeEdgeFunction edgeEdgeFunction(const HelixArc& a0, const HelixArc& a1, double b, const Vec3& p,
                                  const Vec3& q) {
    EdgeEdgeFunction g;
    g.a = a0;
    // The edge vector rotates with the object and does not advance: a helix with no axial part.
    g.e = HelixArc{a1.x - a0.x, Vec3(0.0), a1.W - a0.W, a1.V - a0.V};
    g.p = p;
    g.s = q - p;
    g.b = std::abs(b);
    // Over t in [0, 1]: |a'| is the helix's constant speed, |a''| = b |V|, |e| is constant,
    // |e'| = |V_e|, |e''| = b |V_e|, and |a - p| <= |a(0) - p| + speed.
    const double speed = std::sqrt(glm::dot(a0.axial, a0.axial) + glm::dot(a0.V, a0.V));
    const double edge = glm::length(g.e.x), edgeSpeed = glm::length(g.e.V);
    const double reach = glm::length(a0.x - p) + speed;
    const double s = glm::length(g.s);
    constexpr double kCushion = 1.0 + 1e-9;  // rounding in the bounds themselves
    g.lipschitz = kCushion * s * (speed * edge + reach * edgeSpeed);
    g.speed = speed;
    g.curvatureBase = kCushion * (g.b * glm::length(a0.V) * edge + 2.0 * speed * edgeSpeed);
    g.curvaturePerReach = kCushion * g.b * edgeSpeed;
    const double size = glm::length(a0.x) + glm::length(p) + reach;
    g.tolerance = 1e-12 * size * edge * s;
    return g;
}

double EdgeEdgeFunction::operator()(double t) const {
    const HelixTrig k = helixTrig(b, t);
    return glm::dot(a.at(k, t) - p, glm::cross(e.at(k, t), s));
}

double EdgeEdgeFunction::value(double t, double& derivative) const {
    const HelixTrig k = helixTrig(b, t);
    const Vec3 A = a.at(k, t) - p;
    const Vec3 n = glm::cross(e.at(k, t), s);
    derivative = glm::dot(a.velocity(k), n) + glm::dot(A, glm::cross(e.velocity(k), s));
    return glm::dot(A, n);
}

double EdgeEdgeFunction::valueAndCurvature(double t, double h, double& derivative,
                                           double& curvature) const {
    const HelixTrig k = helixTrig(b, t);
    const Vec3 A = a.at(k, t) - p;
    const Vec3 n = glm::cross(e.at(k, t), s);
    derivative = glm::dot(a.velocity(k), n) + glm::dot(A, glm::cross(e.velocity(k), s));
    // g'' = a''.(e x s) + 2 a'.(e' x s) + (a - p).(e'' x s), with |a - p| <= |A| + speed h / 2.
    const double reach = glm::length(A) + 0.5 * h * speed;
    curvature = glm::length(s) * (curvatureBase + curvaturePerReach * reach);
    return glm::dot(A, n);
}

}  // namespace motionlab::detail
