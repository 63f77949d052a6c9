// Smoothness figures of a motion: path length, total rotation, and the jumps of velocity and
// acceleration across the poses where segments meet. What motionlab-cli analyze prints and
// the editor's plots show.
#pragma once

#include <span>

#include "math/types.h"
#include "motion/polyscrew.h"

namespace motionlab {

// Derivatives with respect to the global parameter u (so a segment, which covers 1/m of u,
// contributes m times its derivative in its local t).
struct MotionDerivatives {
    Vec3 velocity{0.0};         // d O / du of the origin
    Vec3 angularVelocity{0.0};  // world angular velocity, radians per unit u
    Vec3 acceleration{0.0};     // d^2 O / du^2 of the origin
};

// The exact derivatives of segment k at local t in [0, 1]: at t = 0 and t = 1 these are the
// one-sided derivatives at the segment's ends. For a screw the origin moves on a helix:
// velocity m (omega x O + v), acceleration m omega x velocity, angular velocity m omega. For a
// decoupled segment the origin moves on a line (no acceleration) and the rotation turns about
// a fixed world axis. No allocation.
MotionDerivatives segmentDerivatives(const Polyscrew& path, int segment, double t);

struct MotionAnalysis {
    int segments = 0;
    double pathLength = 0.0;     // length of the origin's path (exact: helix and line lengths)
    double totalRotation = 0.0;  // sum of the segments' rotation angles, radians
    double maxSpeed = 0.0;       // largest |velocity| at a segment end, units per u
    double maxAngularSpeed = 0.0;
    // The largest jump |right - left| of the one-sided derivatives across an inner pose (every
    // pose of a closed loop), and the u where it occurs (0 when there is no inner pose).
    double maxLinearVelocityJump = 0.0;
    double maxLinearVelocityJumpU = 0.0;
    double maxAngularVelocityJump = 0.0;
    double maxAngularVelocityJumpU = 0.0;
    double maxLinearAccelerationJump = 0.0;
    double maxLinearAccelerationJumpU = 0.0;
};

// The figures of the whole path. Cost: one pass over the segments; no allocation.
MotionAnalysis analyzeMotion(const Polyscrew& path);

// Speed profile for plots: linear[i] = |dO/du| and angular[i] = |angular velocity| at
// u = i / (size - 1), for spans of equal size (one sample: u = 0). Inside a segment the
// speeds are exact; at a pose where two meet, the segment that starts there is used.
void speedProfile(const Polyscrew& path, std::span<double> linear, std::span<double> angular);

}  // namespace motionlab
