// The runtime world: makeWorld lays out bodies, targets and feet, names round-trip, setTarget
// edits a world, and a warm step allocates nothing.
// [SECTION] Building and editing
// [SECTION] Allocation
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bugs/make_world.h"
#include "support/alloc_counter.h"
#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] Building and editing

TEST(BugWorldBuild, MakeWorldLaysOutBodiesTargetsAndFeet) {
    BugWorldSpec spec;
    BugSpec a = bugAt(Behavior::Controlled, 1, 2, 0.5);
    a.waypoints = {Vec2(5, 5), Vec2(6, 6)};
    BugSpec b = bugAt(Behavior::Controlled, -1, 0);
    b.target = Vec2(-9, 0);
    b.steering = SteeringMode::Spring;
    spec.bugs = {a, bugAt(Behavior::Sumo, 0, 4, 0.0, 3.0), b};
    const BugWorld world = worldOf(spec);
    ASSERT_EQ(world.bugCount(), 3u);
    EXPECT_EQ(world.bodies[0].heading, 0.5);
    EXPECT_EQ(world.bodies[1].mass, 3.0);
    EXPECT_EQ(world.bodies[1].behavior, Behavior::Sumo);
    EXPECT_EQ(world.waypoints.size(), 3u);
    EXPECT_EQ(world.steering[0].waypointCount, 2u);
    EXPECT_TRUE(world.steering[0].hasTarget);
    EXPECT_EQ(world.steering[0].targetX, 5.0);
    EXPECT_FALSE(world.steering[1].hasTarget);
    EXPECT_EQ(world.steering[2].waypointBegin, 2u);
    EXPECT_EQ(world.steering[2].targetX, -9.0);
    EXPECT_EQ(world.steering[0].mode, SteeringMode::Guided);
    EXPECT_EQ(world.steering[2].mode, SteeringMode::Spring);
    EXPECT_EQ(world.feet.size(), 18u);
    EXPECT_EQ(world.legsPerBug, 6);
    EXPECT_EQ(world.step, 0);
    // Guides start at the heads.
    EXPECT_NEAR(world.steering[0].guideX, 1 + std::cos(0.5), 1e-15);
}

TEST(BugWorldBuild, NamesRoundTrip) {
    for (const Behavior b : kBehaviors)
        EXPECT_EQ(behaviorFromName(behaviorName(b)), b);
    for (const SwingMapping m : kSwingMappings)
        EXPECT_EQ(swingMappingFromName(swingMappingName(m)), m);
    for (const LegCoordination c : kLegCoordinations)
        EXPECT_EQ(legCoordinationFromName(legCoordinationName(c)), c);
    for (const SteeringMode m : kSteeringModes)
        EXPECT_EQ(steeringModeFromName(steeringModeName(m)), m);
    EXPECT_EQ(steeringModeName(SteeringMode::Spring), "spring");
    EXPECT_FALSE(steeringModeFromName("Spring").has_value());
    EXPECT_FALSE(behaviorFromName("Sumo").has_value());
    EXPECT_EQ(legCoordinationName(LegCoordination::NoNeighborLift), "no-neighbour-lift");
    EXPECT_EQ(matchWinnerName(MatchWinner::Draw), "draw");
}

TEST(BugWorldBuild, SetTargetReplacesWaypointsAndIgnoresNonFiniteTargets) {
    BugWorldSpec spec;
    BugSpec a = bugAt(Behavior::Controlled, 0, 0);
    a.waypoints = {Vec2(5, 5), Vec2(6, 6)};
    spec.bugs = {a};
    BugWorld world = worldOf(spec);
    setTarget(world, 0, Vec2(-3, 4));
    EXPECT_EQ(world.steering[0].waypointCount, 0u);
    EXPECT_EQ(world.steering[0].targetX, -3.0);
    setTarget(world, 0, Vec2(std::numeric_limits<double>::quiet_NaN(), 0));
    EXPECT_EQ(world.steering[0].targetX, -3.0);
    setTarget(world, 7, Vec2(1, 1));  // no such bug: nothing happens
    setTarget(world, 0, std::nullopt);
    EXPECT_FALSE(world.steering[0].hasTarget);
    EXPECT_FALSE(validate(world, spec.params()).has_value());
}

TEST(BugWorldBuild, AnEmptyWorldSteps) {
    BugWorld world = worldOf(BugWorldSpec{});
    run(world, BugParams{}, 3);
    EXPECT_EQ(world.step, 3);
}

// [SECTION] Allocation

TEST(BugAllocation, AStepAllocatesNothingOnceWarm) {
    const BugWorldSpec spec = busyWorld();
    BugWorld world = worldOf(spec);
    StepOptions options;
    options.threads = 1;  // the counter sees this thread's allocations
    run(world, spec.params(), 20, options);
    AllocationScope scope;
    run(world, spec.params(), 100, options);
    EXPECT_EQ(scope.count(), 0u);
}
