// Rigid transforms as a unit quaternion and a translation: the compact form (7 doubles,
// 16-multiplication products) that subdivision computes in. Pose is the frame form.
#pragma once

#include "math/pose.h"
#include "math/types.h"

namespace motionlab {

// x -> rotate(q, x) + t. q is a unit quaternion of either sign.
struct Rigid {
    Quat q{1.0, 0.0, 0.0, 0.0};
    Vec3 t{0.0, 0.0, 0.0};

    static Rigid fromPose(const Pose& pose);
    // The frame of q (normalised first, so rounding drift of q does not reach the frame).
    Pose toPose() const;

    bool operator==(const Rigid&) const = default;
};

// a after b.
Rigid operator*(const Rigid& a, const Rigid& b);

// S(a, t, b) = exp(t log(b a^-1)) a, the screw from a to b at any real t (see screwBlend in
// screw.h, which this computes). S(a, t, a) = a exactly. t = 1/2, 1/4, 1/8, 9/8 and -1 take
// exact square roots or the inverse, with no trigonometry. Allocates nothing.
Rigid screwBlend(const Rigid& a, double t, const Rigid& b);

// Linear interpolation of the translations and short-arc slerp of the rotations.
Rigid decoupledBlend(const Rigid& a, double t, const Rigid& b);

}  // namespace motionlab
