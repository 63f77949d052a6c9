// Screw motions: the unique rigid motion from one pose to another (Chasles, Mozzi).
//
// [SECTION] Screw       the screw from a start pose S to an end pose E, evaluated at any real t
// [SECTION] Helix       trajectories of points under a screw
#pragma once

#include <span>

#include "math/pose.h"
#include "math/types.h"

namespace motionlab {

// [SECTION] Screw
//
// M(t) = exp(t log(E S^-1)) S: a rotation by t*angle about the axis (axisPoint, axisDirection)
// combined with a translation by t*distance along it. M(0) = S, M(1) = E, and any real t
// extrapolates along the same one-parameter group (subdivision uses t = 9/8). The result does not
// depend on the world frame nor on the object frame.
//
// Evaluation goes through the twist (omega, v) = log(E S^-1) with series branches for small
// angles, so it is exact and continuous through angle = 0, where the axis point recedes to
// infinity. The geometric parameters are derived for display and export only.
struct Screw {
    // Evaluation data.
    Pose start;  // S
    Vec3 omega;  // rotation vector of E S^-1: angle * axisDirection
    Vec3 v;      // translational part of the twist log(E S^-1), world coordinates

    // Geometric parameters.
    Vec3 axisDirection;     // K, unit. Identity motion: +Z. Pure translation: the translation.
    Vec3 axisPoint;         // Q: the point of the axis closest to the world origin. When angle is
                            // 0 the axis is taken through S's origin. Always finite.
    double angle = 0.0;     // b in [0, pi]
    double distance = 0.0;  // d: translation along axisDirection

    // The pose M(t). Allocates nothing; about 60 flops, one sincos.
    Pose evaluate(double t) const;
    // The relative motion D(t) = exp(t log(E S^-1)), so evaluate(t) == displacement(t) * start.
    Pose displacement(double t) const;
    // Where the world point p (rigidly attached to the moving object, taken at t = 0) is at t.
    Vec3 movePoint(const Vec3& p, double t) const;
    // distance / angle; +-infinity for a pure translation, 0 for the identity.
    double pitch() const;
};

// The screw from start to end. Both must be valid poses (Pose::isValid). The rotation angle comes
// from the relative rotation's quaternion with atan2, never acos. At a half-turn (angle = pi
// within rounding) the axis sign is ambiguous: it is chosen deterministically, with the largest
// component of axisDirection positive.
Screw makeScrew(const Pose& start, const Pose& end);
// As above, but at a half-turn the axis sign is chosen so that dot(axisDirection, preferredAxis)
// >= 0. A polyscrew passes the previous screw's axis to keep neighbouring screws continuous.
Screw makeScrew(const Pose& start, const Pose& end, const Vec3& preferredAxis);

// S(a, t, b) = a exp(t log(a^-1 b)) = makeScrew(a, b).evaluate(t) to rounding, without building
// the Screw: the two-pose average that subdivision chains. S(a, t, a) = a exactly. The
// parameters 1/2, 1/4, 1/8, 9/8 and -1 are exact roots or the inverse of E S^-1, computed
// without trigonometry; other t go through the twist. Any real t. Allocates nothing.
Pose screwBlend(const Pose& a, double t, const Pose& b);

// [SECTION] Helix

// Samples the trajectory of world point p (at t = 0) under the screw at out.size() evenly spaced
// t from t0 to t1 inclusive. Allocates nothing. out.size() == 1 gives the point at t0.
void sampleHelix(const Screw& screw, const Vec3& p, double t0, double t1, std::span<Vec3> out);

}  // namespace motionlab
