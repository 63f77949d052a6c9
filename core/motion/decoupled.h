// Decoupled interpolation, for comparison with screws: the position moves on a straight line
// while the rotation follows quaternion slerp. Unlike a screw it depends on the object frame.
#pragma once

#include "math/pose.h"
#include "math/quaternion.h"
#include "math/types.h"

namespace motionlab {

// The same interpolation with the quaternion arc prepared once, for many samples between the
// same two poses. evaluate() allocates nothing.
struct DecoupledSegment {
    Vec3 p0, p1;
    SlerpArc arc;

    // Position p0 + t (p1 - p0), rotation arc.at(t); any real t extrapolates.
    Pose evaluate(double t) const;
};

DecoupledSegment makeDecoupledSegment(const Pose& a, const Pose& b);

}  // namespace motionlab
