#include "bugs/behaviors.h"

#include <algorithm>
#include <cmath>

#include "bugs/forces.h"

namespace motionlab {

namespace {

// The guide walks at most speed x dt towards goal, then is kept within lead of the head.
void walkGuide(BugSteering& s, Vec2 head, Vec2 goal, double speed, const BugPhysics& physics,
               double dt) {
    const double dx = goal.x - s.guideX, dy = goal.y - s.guideY;
    const double distance = std::sqrt(dx * dx + dy * dy);
    const double stride = speed * dt;
    if (distance <= stride) {
        s.guideX = goal.x;
        s.guideY = goal.y;
    } else {
        const double t = stride / distance;
        s.guideX += t * dx;
        s.guideY += t * dy;
    }
    const double ex = s.guideX - head.x, ey = s.guideY - head.y;
    const double ahead = std::sqrt(ex * ex + ey * ey);
    if (ahead > physics.guideLead) {
        const double t = physics.guideLead / ahead;
        s.guideX = head.x + t * ex;
        s.guideY = head.y + t * ey;
    }
}

// A controlled bug's goal: its target, after moving on to the next waypoint if the head has
// reached the current one. A lone target (or a single waypoint) stays the goal.
std::optional<Vec2> controlledGoal(BugSteering& s, Vec2 head, std::span<const Vec2> waypoints,
                                   double reach) {
    if (!s.hasTarget) return std::nullopt;
    const double dx = s.targetX - head.x, dy = s.targetY - head.y;
    if (s.waypointCount > 1 && dx * dx + dy * dy <= reach * reach) {
        s.waypointIndex = (s.waypointIndex + 1) % s.waypointCount;
        const Vec2& next = waypoints[std::size_t{s.waypointBegin} + s.waypointIndex];
        s.targetX = next.x;
        s.targetY = next.y;
    }
    return Vec2(s.targetX, s.targetY);
}

Attraction atHead(double fx, double fy, double cosA, double sinA) {
    return Attraction{fx, fy, fx * -sinA + fy * cosA};
}

}  // namespace

Vec2 goalOnBug(Behavior behavior, double x, double y, double cosA, double sinA, Vec2 seekerHead,
               double followGap) {
    switch (behavior) {
        case Behavior::Aggressive:
            return Vec2(x + cosA, y + sinA);
        case Behavior::Submissive: {
            // The gap runs from the tail towards the follower's head, not along the leader's
            // heading: along the heading, every wobble of the leader would swing the goal on a
            // lever of 1 + gap, and down a chain of followers the wobble would grow.
            const Vec2 tail(x - cosA, y - sinA);
            const double dx = seekerHead.x - tail.x, dy = seekerHead.y - tail.y;
            const double d = std::sqrt(dx * dx + dy * dy);
            if (followGap == 0.0 || d == 0.0) return tail;
            const double t = std::min(followGap, d) / d;
            return Vec2(tail.x + t * dx, tail.y + t * dy);
        }
        default:
            return Vec2(x, y);
    }
}

Attraction steer(const BugBody& body, double cosA, double sinA, bool isOut,
                 std::optional<Vec2> goal, BugSteering& steering, std::span<const Vec2> waypoints,
                 const BugPhysics& physics, double dt) {
    const Vec2 head(body.x + cosA, body.y + sinA);
    if (body.behavior == Behavior::Controlled)
        goal = controlledGoal(steering, head, waypoints, physics.waypointReach);
    const bool guided = body.behavior == Behavior::Controlled ||
                        body.behavior == Behavior::Aggressive ||
                        body.behavior == Behavior::Submissive;
    if (!guided || !goal) {
        steering.guideX = head.x;
        steering.guideY = head.y;
    }
    if (!goal || body.behavior == Behavior::Idle) return Attraction{};
    if (body.behavior == Behavior::Sumo) {
        if (isOut) return Attraction{};
        const double dx = goal->x - head.x, dy = goal->y - head.y;
        const double distance = std::sqrt(dx * dx + dy * dy);
        if (distance == 0.0) return Attraction{};  // no direction to pull in
        const double pull = body.mass * physics.sumoPull / distance;
        return atHead(pull * dx, pull * dy, cosA, sinA);
    }
    const double speed =
        body.behavior == Behavior::Controlled ? physics.guideSpeed : physics.chaseSpeed;
    if (body.behavior == Behavior::Controlled && steering.mode == SteeringMode::Spring) {
        // The lecture's raw spring: the attractor is the target itself, and the spring breaks
        // while the target is beyond the attraction radius.
        steering.guideX = goal->x;
        steering.guideY = goal->y;
    } else {
        walkGuide(steering, head, *goal, speed, physics, dt);
    }
    const Vec2 spring = attractionProfile(Vec2(steering.guideX - head.x, steering.guideY - head.y),
                                          physics.attractionRadius);
    return atHead(physics.attractionGain * spring.x, physics.attractionGain * spring.y, cosA, sinA);
}

}  // namespace motionlab
