// Unit quaternions for rotations: conversion to and from frames, and slerp.
#pragma once

#include "math_types.h"

namespace motionlab {

// The unit quaternion of the rotation whose matrix has columns I, J, K (a right-handed
// orthonormal frame). Shepperd's method: exact to rounding for every rotation, including
// half-turns. The result has w >= 0; for a half-turn (w == 0) the largest of |x|, |y|, |z| is
// made positive, so the sign is a deterministic function of the frame.
Quat quatFromFrame(const Vec3& I, const Vec3& J, const Vec3& K);

// The frame (columns I, J, K) of a unit quaternion. Costs about 20 multiplications.
void frameFromQuat(const Quat& q, Vec3& I, Vec3& J, Vec3& K);

// Rotates v by the unit quaternion q (q v q*).
Vec3 rotate(const Quat& q, const Vec3& v);

// q or -q, whichever has w >= 0 (with the half-turn rule of quatFromFrame).
Quat canonical(const Quat& q);

// Spherical linear interpolation (Shoemake) along the short arc: q0 at u = 0, q1 (or -q1) at
// u = 1; any real u extrapolates along the same great circle. The angle is taken with atan2 of
// |q0 - q1| and |q0 + q1|, and the weights use sin(x)/x, so nearly equal quaternions interpolate
// without loss and identical ones return q0. Inputs must be unit quaternions.
Quat slerp(const Quat& q0, const Quat& q1, double u);

// Rotation angle in [0, pi] of a unit quaternion, 2 atan2(|v|, |w|).
double rotationAngle(const Quat& q);

// A quaternion's four components are finite and its norm is within tol of 1.
bool isUnit(const Quat& q, double tol = 1e-9);

}  // namespace motionlab
