// Behaviours: a submissive bug follows the bug ahead of it to its tail, an aggressive one reaches
// its target's head, a controlled one visits its waypoints or follows its target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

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
