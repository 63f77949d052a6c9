#include "bugs/world.h"

#include <cmath>
#include <string>

#include "bugs/spec_checks.h"
#include "text/format.h"

namespace motionlab {

using namespace bug_checks;

std::string_view matchWinnerName(MatchWinner winner) {
    switch (winner) {
        case MatchWinner::None:
            return "none";
        case MatchWinner::User:
            return "user";
        case MatchWinner::Sumo:
            return "sumo";
        case MatchWinner::Draw:
            return "draw";
    }
    return {};
}

std::optional<FieldError> validateShape(const BugWorld& world, const BugParams& params) {
    const std::size_t n = world.bodies.size();
    if (world.steering.size() != n || world.outStep.size() != n)
        return FieldError{"bugs", "the steering and out-step arrays must have one entry per bug"};
    if (world.legsPerBug != params.gait.legs)
        return FieldError{"gait.legs", "the world's bugs have " + std::to_string(world.legsPerBug) +
                                           " legs, the parameters " +
                                           std::to_string(params.gait.legs) +
                                           "; call placeFeet after changing the number of legs"};
    const std::size_t feet = n * static_cast<std::size_t>(world.legsPerBug);
    if (world.feet.size() != feet || world.swings.size() != feet)
        return FieldError{"gait.legs", "the feet and swing arrays must have legs x bugs entries"};
    return std::nullopt;
}

std::optional<FieldError> validate(const BugWorld& world, const BugParams& params) {
    if (auto e = validate(params)) return e;
    if (world.ring) {
        if (auto e = checkRing(*world.ring)) return e;
    }
    if (auto e = checkTrees(world.trees)) return e;
    if (auto e = checkBugCount(world.bodies.size())) return e;
    if (auto e = validateShape(world, params)) return e;
    const std::size_t n = world.bodies.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string path = text::elementPath("bugs", i);
        const BugBody& b = world.bodies[i];
        if (auto e = checkBehavior(path + ".behavior", b.behavior)) return e;
        if (auto e = checkMass(path + ".mass", b.mass, params)) return e;
        if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.heading) ||
            !std::isfinite(b.vx) || !std::isfinite(b.vy) || !std::isfinite(b.omega))
            return FieldError{path, "position, heading and velocities must be finite numbers"};
        const BugSteering& s = world.steering[i];
        if (!std::isfinite(s.guideX) || !std::isfinite(s.guideY) || !std::isfinite(s.targetX) ||
            !std::isfinite(s.targetY))
            return FieldError{path + ".target", "guide and target must be finite numbers"};
        if (auto e = checkSteering(path + ".steering", s.mode)) return e;
        if (std::size_t{s.waypointBegin} + s.waypointCount > world.waypoints.size() ||
            (s.waypointCount > 0 && s.waypointIndex >= s.waypointCount))
            return FieldError{path + ".waypoints",
                              "the waypoint range is outside the world's list"};
    }
    return std::nullopt;
}

void setTarget(BugWorld& world, std::size_t bug, std::optional<Vec2> target) {
    if (bug >= world.steering.size()) return;
    BugSteering& s = world.steering[bug];
    if (target && !(std::isfinite(target->x) && std::isfinite(target->y))) return;
    s.waypointBegin = 0;
    s.waypointCount = 0;
    s.waypointIndex = 0;
    s.hasTarget = target.has_value();
    if (target) {
        s.targetX = target->x;
        s.targetY = target->y;
    }
}

}  // namespace motionlab
