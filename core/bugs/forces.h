// The lecture's force profiles and friction, as small inline functions that the step and the
// tests share (docs/bugs.md, "The model").
#pragma once

#include <cmath>

#include "math/types.h"

namespace motionlab {

// R_d(V) = (d - |V|) V/|V| when |V| < d, else 0: repulsion that fades linearly to 0 at distance
// d. V is the vector from the repeller to the repelled centre. V = 0 has no direction and gives
// 0 (the step separates coincident bugs itself).
inline Vec2 repulsionProfile(Vec2 v, double d) {
    const double length2 = v.x * v.x + v.y * v.y;
    if (!(length2 < d * d) || length2 == 0.0) return Vec2(0.0, 0.0);
    const double length = std::sqrt(length2);
    const double scale = (d - length) / length;
    return Vec2(scale * v.x, scale * v.y);
}

// A_d(V) = |V| V/|V| = V when |V| < d, else 0: a unit-stiffness spring that breaks beyond d.
// V is the vector from the head to the attractor.
inline Vec2 attractionProfile(Vec2 v, double d) {
    const double length2 = v.x * v.x + v.y * v.y;
    if (!(length2 < d * d)) return Vec2(0.0, 0.0);
    return v;
}

// The lecture's thresholded friction over one step, loss = friction x dt: a velocity slower
// than loss stops; a faster one loses loss of its speed. The result is v times a factor in
// [0, 1], so friction never reverses a velocity.
inline void applyLinearFriction(double& vx, double& vy, double loss) {
    if (!(loss > 0.0)) return;
    const double speed = std::sqrt(vx * vx + vy * vy);
    if (speed < loss) {
        vx = 0.0;
        vy = 0.0;
        return;
    }
    const double keep = 1.0 - loss / speed;  // in [0, 1): loss / speed <= 1 exactly
    vx *= keep;
    vy *= keep;
}

// The same for the angular velocity: |omega| < loss stops it, otherwise it loses loss.
inline void applyAngularFriction(double& omega, double loss) {
    if (!(loss > 0.0)) return;
    if (std::abs(omega) < loss) {
        omega = 0.0;
    } else {
        omega -= std::copysign(loss, omega);  // exact sign: |omega| >= loss; no branch
    }
}

}  // namespace motionlab
