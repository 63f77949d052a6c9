// Shared helpers for the bug-world tests: small worlds (and a busy one, and a sumo match),
// stepping, and geometry written out here independently of core/ (heads, tails, hip frames).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "bugs/grid.h"
#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "bugs/world.h"

namespace motionlab::test {

inline BugSpec bugAt(Behavior behavior, double x, double y, double heading = 0.0,
                     double mass = kDefaultMass) {
    BugSpec bug;
    bug.behavior = behavior;
    bug.position = Vec2(x, y);
    bug.heading = heading;
    bug.mass = mass;
    return bug;
}

// A world of the given bugs with default parameters, checked by validate().
inline BugWorld worldOf(const BugWorldSpec& spec) {
    const std::optional<FieldError> error = validate(spec);
    EXPECT_FALSE(error.has_value()) << error->toString();
    return makeWorld(spec);
}

// Steps world count times, failing the test on an error.
inline void run(BugWorld& world, const BugParams& params, int count,
                const StepOptions& options = {}) {
    for (int i = 0; i < count; ++i) {
        const std::optional<FieldError> error = stepWorld(world, params, options);
        ASSERT_FALSE(error.has_value()) << error->toString();
    }
}

inline Vec2 centerOf(const BugBody& b) {
    return Vec2(b.x, b.y);
}
inline Vec2 headOf(const BugBody& b) {
    return Vec2(b.x + std::cos(b.heading), b.y + std::sin(b.heading));
}
inline Vec2 tailOf(const BugBody& b) {
    return Vec2(b.x - std::cos(b.heading), b.y - std::sin(b.heading));
}
inline double distance(Vec2 a, Vec2 b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// A world point in the frame of leg k's hip (origin at the hip's point on the floor, axes of
// the body), for hips at hipRadius (cos t, sin t), t = 2 pi (k + 1/2) / legs.
inline Vec2 inHipFrame(const BugBody& b, const GaitParams& gait, int k, Vec2 world) {
    const double t = 2.0 * kPi * (k + 0.5) / gait.legs;
    const double c = std::cos(b.heading), s = std::sin(b.heading);
    const double dx = world.x - b.x, dy = world.y - b.y;
    return Vec2(c * dx + s * dy - gait.hipRadius * std::cos(t),
                -s * dx + c * dy - gait.hipRadius * std::sin(t));
}

// Leg k's rest point in its hip's frame.
inline Vec2 restPoint(const GaitParams& gait, int k) {
    const double t = 2.0 * kPi * (k + 0.5) / gait.legs;
    return Vec2((gait.restRadius - gait.hipRadius) * std::cos(t),
                (gait.restRadius - gait.hipRadius) * std::sin(t));
}

inline bool allFinite(const BugWorld& w) {
    for (const BugBody& b : w.bodies)
        for (double v : {b.x, b.y, b.heading, b.vx, b.vy, b.omega})
            if (!std::isfinite(v)) return false;
    for (const BugSteering& s : w.steering)
        for (double v : {s.guideX, s.guideY, s.targetX, s.targetY})
            if (!std::isfinite(v)) return false;
    for (const Foot& f : w.feet)
        for (double v : {f.x, f.y, f.z})
            if (!std::isfinite(v)) return false;
    for (const Swing& s : w.swings)
        for (double v : {s.startX, s.startY, s.targetX, s.targetY, s.duration, s.elapsed})
            if (!std::isfinite(v)) return false;
    return true;
}

// A few hundred bugs (enough for the step to share them between threads) of every behaviour,
// in a ring with trees, walking in tripods.
inline BugWorldSpec busyWorld(std::uint64_t seed = 11) {
    BugWorldSpec base;
    base.ring = Ring{Vec2(0, 0), 35};
    base.trees = {Tree{Vec2(10, 0), 2}, Tree{Vec2(-15, 12), 1}};
    base.gait.coordination = LegCoordination::Tripod;
    base.gait.mapping = SwingMapping::Smoothstep;
    base.seed = seed;
    return randomWorldSpec(base, 300, seed);
}

// Two sumo bugs facing each other in a ring of radius 12.
inline BugWorldSpec sumoPair(double heavy, double light, double dt = 1.0) {
    BugWorldSpec spec;
    spec.dt = dt;
    spec.ring = Ring{Vec2(0.0, 0.0), 12.0};
    spec.bugs = {bugAt(Behavior::Sumo, -4, 0, 0.0, heavy), bugAt(Behavior::Sumo, 4, 0, kPi, light)};
    return spec;
}

// The indices of points strictly within radius of p (|q - p|^2 < radius^2), in increasing order,
// into out: through the grid's candidates, and by testing every point (the reference).
inline void gridNeighbors(const UniformGrid& grid, std::span<const Vec2> points, Vec2 p,
                          double radius, std::vector<std::uint32_t>& out) {
    out.clear();
    const double r2 = radius * radius;
    forEachCandidate(grid, p.x, p.y, radius, [&](std::uint32_t slot) {
        const std::uint32_t i = grid.items[slot];
        const double dx = points[i].x - p.x, dy = points[i].y - p.y;
        if (dx * dx + dy * dy < r2) out.push_back(i);
    });
    std::sort(out.begin(), out.end());
}

inline void bruteForceNeighbors(std::span<const Vec2> points, Vec2 p, double radius,
                                std::vector<std::uint32_t>& out) {
    out.clear();
    const double r2 = radius * radius;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double dx = points[i].x - p.x, dy = points[i].y - p.y;
        if (dx * dx + dy * dy < r2) out.push_back(static_cast<std::uint32_t>(i));
    }
}

}  // namespace motionlab::test
