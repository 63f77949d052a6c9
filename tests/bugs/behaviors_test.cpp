// Behaviours: a submissive bug follows the bug ahead of it to its tail, an aggressive one reaches
// its target's head, a controlled one visits its waypoints or follows its target, through its
// guide or (spring steering) on the lecture's raw spring, which breaks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "bugs/behaviors.h"
#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

TEST(BugBehaviors, ASubmissiveFollowerSettlesBehindItsLeadersTail) {
    BugWorldSpec spec;
    // A leader too heavy to be pushed (its friction holds it), and a follower behind, to its left.
    spec.bugs = {bugAt(Behavior::Idle, 0, 0, 0.0, 1000.0),
                 bugAt(Behavior::Submissive, -8, 1.5, 0.3)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 600);
    const BugBody& leader = world.bodies[0];
    const BugBody& follower = world.bodies[1];
    // Balance of spring and repulsion on the line: gain_A (D - 2) = gain_R (5 - D), D = 3.5,
    // within the friction's dead band (0.1 of force on a unit mass).
    EXPECT_NEAR(distance(centerOf(follower), centerOf(leader)), 3.5, 0.06);
    EXPECT_LT(follower.x, leader.x - 3.0);  // behind
    EXPECT_NEAR(distance(headOf(follower), tailOf(leader)), 1.5, 0.06);
    // Facing the leader's tail.
    const Vec2 tail = tailOf(leader), head = headOf(follower);
    const double toTail = std::atan2(tail.y - follower.y, tail.x - follower.x);
    EXPECT_NEAR(std::remainder(follower.heading - toTail, 2 * kPi), 0.0, 0.05);
    (void)head;
    EXPECT_EQ(follower.vx, 0.0);  // settled
    EXPECT_EQ(follower.vy, 0.0);
}

TEST(BugBehaviors, ASubmissiveBugFollowsOnlyABugAheadOfIt) {
    BugWorldSpec spec;
    // The only other bug is behind it: it has no one to follow and stays where it is.
    spec.bugs = {bugAt(Behavior::Submissive, 0, 0, 0.0), bugAt(Behavior::Idle, -7, 0)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 100);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));
}

TEST(BugBehaviors, AnAggressiveBugReachesItsTargetsHead) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0, 0.0, 1000.0),
                 bugAt(Behavior::Aggressive, -6, -4, 0.5)};
    BugWorld world = worldOf(spec);
    double closest = 1e9;
    int reachedAt = -1;
    for (int step = 1; step <= 600; ++step) {
        run(world, spec.params(), 1);
        const double d = distance(headOf(world.bodies[1]), headOf(world.bodies[0]));
        closest = std::min(closest, d);
        if (reachedAt < 0 && d < 1.6) reachedAt = step;
    }
    // Head to head, spring against repulsion: the heads settle 1.5 apart, the centres 3.5.
    ASSERT_GT(reachedAt, 0);
    EXPECT_LT(reachedAt, 300);
    EXPECT_NEAR(distance(headOf(world.bodies[1]), headOf(world.bodies[0])), 1.5, 0.06);
    EXPECT_GT(closest, 1.0);  // soft repulsion keeps the bodies apart
}

TEST(BugBehaviors, AControlledBugVisitsItsWaypointsInTurn) {
    BugWorldSpec spec;
    BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
    bug.waypoints = {Vec2(12, 0), Vec2(12, 12), Vec2(0, 12)};
    spec.bugs = {bug};
    BugWorld world = worldOf(spec);
    std::vector<std::uint32_t> visited;
    std::uint32_t current = world.steering[0].waypointIndex;
    for (int step = 0; step < 2000; ++step) {
        run(world, spec.params(), 1);
        const std::uint32_t now = world.steering[0].waypointIndex;
        if (now != current) {
            // It moves on only once its head has come within reach of the waypoint it leaves.
            EXPECT_LE(distance(headOf(world.bodies[0]), bug.waypoints[current]),
                      spec.physics.waypointReach);
            visited.push_back(now);
            current = now;
        }
    }
    ASSERT_GE(visited.size(), 4u);
    for (std::size_t i = 0; i < visited.size(); ++i)
        EXPECT_EQ(visited[i], (i + 1) % 3);
    // The guide walks at guide_speed: the bug cruises at about that speed, never much faster.
    double fastest = 0.0;
    for (int step = 0; step < 500; ++step) {
        run(world, spec.params(), 1);
        fastest = std::max(fastest, std::hypot(world.bodies[0].vx, world.bodies[0].vy));
    }
    EXPECT_GT(fastest, 0.5 * spec.physics.guideSpeed);
    EXPECT_LT(fastest, 3.0 * spec.physics.guideSpeed);
}

TEST(BugBehaviors, AControlledBugWithoutATargetFeelsNoAttraction) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Controlled, 0, 0), bugAt(Behavior::Idle, 30, 0)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 50);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));
    // The editor's mouse: a target set later pulls it; clearing it lets it coast to a stop.
    setTarget(world, 0, Vec2(0.0, 10.0));
    run(world, spec.params(), 200);
    EXPECT_LT(distance(headOf(world.bodies[0]), Vec2(0.0, 10.0)), 0.5);
    setTarget(world, 0, std::nullopt);
    run(world, spec.params(), 100);
    EXPECT_EQ(world.bodies[0].vx, 0.0);
    EXPECT_EQ(world.bodies[0].vy, 0.0);
}

// Spring steering.

namespace {

// A controlled bug at the origin facing +x (head at (1, 0)) with the given target and mode.
BugSpec steeredBug(Vec2 target, SteeringMode mode) {
    BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
    bug.target = target;
    bug.steering = mode;
    return bug;
}

}  // namespace

TEST(BugSpringSteering, TheGuideIsTheTargetItselfAfterAStep) {
    for (const Vec2 target : {Vec2(2.5, 1.0), Vec2(20.0, -7.0)}) {
        BugWorldSpec spec;
        spec.bugs = {steeredBug(target, SteeringMode::Spring),
                     steeredBug(target, SteeringMode::Guided)};
        spec.bugs[1].position = Vec2(0, 40);  // out of the first one's reach
        spec.bugs[1].target = target + Vec2(0, 40);
        BugWorld world = worldOf(spec);
        EXPECT_EQ(world.steering[0].mode, SteeringMode::Spring);
        run(world, spec.params(), 1);
        EXPECT_EQ(world.steering[0].guideX, target.x);
        EXPECT_EQ(world.steering[0].guideY, target.y);
        // A guided bug's guide walked guide_speed from the head instead.
        const Vec2 guided(world.steering[1].guideX, world.steering[1].guideY);
        EXPECT_NEAR(distance(guided, Vec2(1, 40)), spec.physics.guideSpeed, 1e-12);
    }
}

TEST(BugSpringSteering, TheSpringPullsWithADExactlyWithinTheRadiusAndBreaksBeyondIt) {
    BugPhysics physics;
    physics.attractionGain = 0.75;
    BugBody body;
    body.behavior = Behavior::Controlled;
    const std::vector<Vec2> noWaypoints;
    BugSteering s;
    s.mode = SteeringMode::Spring;
    s.hasTarget = true;
    // Within the radius: F = gain (target - head), torque F . j with j = (0, 1).
    s.targetX = 1.0 + 1.25;
    s.targetY = 0.5;
    Attraction a = steer(body, 1.0, 0.0, false, std::nullopt, s, noWaypoints, physics, 1.0);
    EXPECT_EQ(a.fx, 0.75 * 1.25);
    EXPECT_EQ(a.fy, 0.75 * 0.5);
    EXPECT_EQ(a.torque, 0.75 * 0.5);
    EXPECT_EQ(s.guideX, 2.25);
    // Beyond it (3.5 > 3 from the head), and exactly at it: no pull at all.
    for (const double reach : {3.5, 3.0}) {
        s.targetX = 1.0 + reach;
        s.targetY = 0.0;
        a = steer(body, 1.0, 0.0, false, std::nullopt, s, noWaypoints, physics, 1.0);
        EXPECT_EQ(a.fx, 0.0) << reach;
        EXPECT_EQ(a.fy, 0.0) << reach;
        EXPECT_EQ(a.torque, 0.0) << reach;
        EXPECT_EQ(s.guideX, 1.0 + reach);  // the attractor is still the target
    }
    // A guided bug with the same far target is pulled, by its guide.
    s.mode = SteeringMode::Guided;
    s.guideX = 1.0;
    s.guideY = 0.0;
    a = steer(body, 1.0, 0.0, false, std::nullopt, s, noWaypoints, physics, 1.0);
    EXPECT_NEAR(a.fx, 0.75 * physics.guideSpeed, 1e-15);
}

TEST(BugSpringSteering, ABugAtRestWithATargetBeyondTheRadiusStaysAtRest) {
    BugWorldSpec spec;
    spec.bugs = {steeredBug(Vec2(6.0, 0.0), SteeringMode::Spring),
                 steeredBug(Vec2(6.0, 30.0), SteeringMode::Guided)};
    spec.bugs[1].position = Vec2(0, 30);
    // A neighbour just inside the repulsion radius pushes the spring bug along -y only.
    spec.bugs.push_back(bugAt(Behavior::Idle, 0, 4.5, 0.0, 1e6));
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 100);
    const BugBody& spring = world.bodies[0];
    EXPECT_EQ(spring.x, 0.0);  // no pull along x: only the repulsion moved it
    EXPECT_LT(spring.y, 0.0);
    EXPECT_EQ(spring.heading, 0.0);
    EXPECT_EQ(spring.vx, 0.0);
    EXPECT_EQ(spring.vy, 0.0);          // and friction stopped it once out of the repulsion
    EXPECT_GT(world.bodies[1].x, 3.0);  // the guided bug walked to its target
}

TEST(BugSpringSteering, AFastDragBreaksTheSpringAndTheBugCoastsToAStop) {
    BugWorldSpec spec;
    spec.bugs = {steeredBug(Vec2(2.5, 0.0), SteeringMode::Spring)};
    BugWorld world = worldOf(spec);
    // A target dragged slowly (0.3 a frame): the spring pulls the bug along.
    for (int k = 0; k < 60; ++k) {
        setTarget(world, 0, Vec2(2.5 + 0.3 * k, 0.0));
        run(world, spec.params(), 1);
    }
    const double x = world.bodies[0].x;
    EXPECT_GT(x, 5.0);
    // Dragged 10 ahead at once: beyond the radius, the spring breaks and only friction acts.
    setTarget(world, 0, Vec2(x + 11.0, 0.0));
    double speed = std::hypot(world.bodies[0].vx, world.bodies[0].vy);
    ASSERT_GT(speed, 0.0);
    for (int k = 0; k < 100; ++k) {
        run(world, spec.params(), 1);
        const double now = std::hypot(world.bodies[0].vx, world.bodies[0].vy);
        EXPECT_LE(now, speed) << "step " << k;
        speed = now;
    }
    EXPECT_EQ(speed, 0.0);
    EXPECT_LT(world.bodies[0].x, x + 8.0);  // it never got there
}
