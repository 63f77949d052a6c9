// Unit quaternions for rotations: conversion to and from frames, and slerp.
#pragma once

#include "math/types.h"

namespace motionlab {

// The unit quaternion of the rotation whose matrix has columns I, J, K (a right-handed
// orthonormal frame). Shepperd's method: exact to rounding for every rotation, including
// half-turns. The result has w >= 0; for a half-turn (w == 0) the largest of |x|, |y|, |z| is
// made positive, so the sign is a deterministic function of the frame.
Quat quatFromFrame(const Vec3& I, const Vec3& J, const Vec3& K);

// The frame (columns I, J, K) of a unit quaternion. Costs about 20 multiplications.
void frameFromQuat(const Quat& q, Vec3& I, Vec3& J, Vec3& K);

// Rotates v by the unit quaternion q (q v q*). About 30 flops; inline for the hot loops.
inline Vec3 rotate(const Quat& q, const Vec3& v) {
    const Vec3 u(q.x, q.y, q.z);
    const Vec3 uv = glm::cross(u, v);
    return v + 2.0 * (q.w * uv + glm::cross(u, uv));
}

// The half-turn case of canonical (w == 0).
Quat canonicalHalfTurn(const Quat& q);

// q or -q, whichever has w >= 0 (with the half-turn rule of quatFromFrame).
inline Quat canonical(const Quat& q) {
    if (q.w > 0.0) return q;
    if (q.w < 0.0) return Quat(-q.w, -q.x, -q.y, -q.z);
    return canonicalHalfTurn(q);
}

// The great-circle arc from q0 to q1 (or -q1, whichever is nearer: the short arc), prepared once
// for evaluation at many parameters.
struct SlerpArc {
    Quat q0, q1;             // q1 on q0's hemisphere
    double omega = 0.0;      // angle between q0 and q1 on the unit 3-sphere, in [0, pi/2]
    double sincOmega = 1.0;  // sin(omega) / omega

    // The unit quaternion at u: q0 at 0, q1 at 1, any real u extrapolates. No allocation.
    Quat at(double u) const;
};
// The angle is taken with atan2 of |q0 - q1| and |q0 + q1|, and the weights use sin(x)/x, so nearly
// equal quaternions interpolate without loss and identical ones give q0. Inputs must be unit.
SlerpArc makeSlerpArc(const Quat& q0, const Quat& q1);

// Spherical linear interpolation (Shoemake) along the short arc: makeSlerpArc(q0, q1).at(u).
Quat slerp(const Quat& q0, const Quat& q1, double u);

// Euler angles (radians) for display and typing: the rotation about world X by e.x, then about
// world Y by e.y, then about world Z by e.z (q = qz qy qx). eulerFromQuat returns e.y in
// [-pi/2, pi/2] and e.x, e.z in (-pi, pi]; at e.y = +-pi/2 (gimbal lock) it puts the whole
// turn about the vertical into e.z and returns e.x = 0.
Quat quatFromEuler(const Vec3& e);
Vec3 eulerFromQuat(const Quat& q);

// A quaternion's four components are finite and its norm is within tol of 1.
bool isUnit(const Quat& q, double tol = 1e-9);

}  // namespace motionlab
