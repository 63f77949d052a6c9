#include "bugs/make_world.h"

#include <cmath>
#include <random>

#include "bugs/gait.h"
#include "bugs/random_world.h"
#include "bugs/ring.h"
#include "bugs/sin_cos.h"

namespace motionlab {

void placeFeet(BugWorld& world, const GaitParams& gait, std::uint64_t seed) {
    const LegLayout layout = legLayout(gait);
    const std::size_t n = world.bodies.size();
    const auto legs = static_cast<std::size_t>(layout.legs);
    world.legsPerBug = layout.legs;
    world.feet.assign(n * legs, Foot{});
    world.swings.assign(n * legs, Swing{});
    // A stream of its own, so that the feet do not repeat the draws that placed random bugs.
    std::mt19937_64 engine(seed ^ 0x9E3779B97F4A7C15ULL);
    for (std::size_t i = 0; i < n; ++i) {
        const BugBody& body = world.bodies[i];
        const SinCos trig = sinCos(body.heading);
        const double c = trig.cos, s = trig.sin;
        for (std::size_t k = 0; k < legs; ++k) {
            // Uniform in the zone's disc.
            const double r = gait.zoneRadius * std::sqrt(unitInterval(engine()));
            const double angle = 2.0 * kPi * unitInterval(engine());
            const SinCos around = sinCos(angle);
            const double u = layout.restX[k] + r * around.cos;
            const double v = layout.restY[k] + r * around.sin;
            const Vec2 p = hipToWorld(body.x, body.y, c, s, layout.hipX[k], layout.hipY[k], u, v);
            Swing& swing = world.swings[i * legs + k];
            swing.startX = swing.targetX = u;
            swing.startY = swing.targetY = v;
            world.feet[i * legs + k] = Foot{p.x, p.y, 0.0, FootState::ToeDown};
        }
    }
}

BugWorld makeWorld(const BugWorldSpec& spec) {
    BugWorld world;
    world.ring = spec.ring;
    world.trees = spec.trees;
    const std::size_t n = spec.bugs.size();
    world.bodies.resize(n);
    world.steering.resize(n);
    world.outStep.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const BugSpec& bug = spec.bugs[i];
        BugBody& body = world.bodies[i];
        body.x = bug.position.x;
        body.y = bug.position.y;
        body.heading = bug.heading;
        body.mass = bug.mass;
        body.behavior = bug.behavior;
        BugSteering& s = world.steering[i];
        const SinCos trig = sinCos(bug.heading);
        s.guideX = bug.position.x + trig.cos;  // at the head
        s.guideY = bug.position.y + trig.sin;
        s.mode = bug.steering;
        s.waypointBegin = static_cast<std::uint32_t>(world.waypoints.size());
        if (bug.target) {
            world.waypoints.push_back(*bug.target);
        } else {
            world.waypoints.insert(world.waypoints.end(), bug.waypoints.begin(),
                                   bug.waypoints.end());
        }
        s.waypointCount = static_cast<std::uint32_t>(world.waypoints.size() - s.waypointBegin);
        if (s.waypointCount > 0) {
            s.hasTarget = true;
            s.targetX = world.waypoints[s.waypointBegin].x;
            s.targetY = world.waypoints[s.waypointBegin].y;
        }
    }
    placeFeet(world, spec.gait, spec.seed);
    markOutOfRing(world);
    updateMatch(world);
    return world;
}

}  // namespace motionlab
