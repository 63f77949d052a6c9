// The sumo ring and the match: the heavier bug pushes the lighter out, equals stand still, the
// match ends when a side has no bug left in the ring, and bugs out at the start are out.
#include <gtest/gtest.h>

#include <cstdint>

#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

TEST(BugRing, AHeavierSumoBugPushesALighterOneOutOfTheRing) {
    const BugWorldSpec spec = sumoPair(2.0, 1.0);
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 300);
    EXPECT_EQ(world.outStep[0], -1);
    ASSERT_GT(world.outStep[1], 0);
    EXPECT_LT(world.outStep[1], 100);
    // Marked at the step its centre left the ring, and never again.
    const std::int64_t out = world.outStep[1];
    run(world, spec.params(), 50);
    EXPECT_EQ(world.outStep[1], out);
}

TEST(BugRing, EqualSumoBugsPushToAStandstill) {
    // A sumo bug pulls with mass x sumo_pull: equal masses, equal pulls, nobody wins.
    const BugWorldSpec spec = sumoPair(1.5, 1.5);
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 1000);
    EXPECT_EQ(world.outStep[0], -1);
    EXPECT_EQ(world.outStep[1], -1);
    EXPECT_NEAR(world.bodies[0].x, -world.bodies[1].x, 1e-9);
}

TEST(BugRing, TheMatchEndsWhenOneSideHasNoBugLeftInTheRing) {
    // Several heavy sumo bugs against the user's light bug, which does not fight back.
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Idle, 0, 0), bugAt(Behavior::Sumo, -5, 1, 0.0, 3.0),
                 bugAt(Behavior::Sumo, 5, -1, kPi, 3.0),
                 bugAt(Behavior::Sumo, 0, 6, -kPi / 2, 3.0)};
    BugWorld world = worldOf(spec);
    EXPECT_EQ(world.match.winner, MatchWinner::None);
    for (int step = 0; step < 2000 && world.match.winner == MatchWinner::None; ++step)
        run(world, spec.params(), 1);
    ASSERT_EQ(world.match.winner, MatchWinner::Sumo);
    EXPECT_EQ(world.match.endStep, world.outStep[0]);
    // Over is over.
    run(world, spec.params(), 100);
    EXPECT_EQ(world.match.winner, MatchWinner::Sumo);
}

TEST(BugRing, BugsOutsideTheRingAtTheStartAreOutAtStepZero) {
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Controlled, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    BugWorld userWins = worldOf(spec);
    EXPECT_EQ(userWins.outStep[1], 0);
    EXPECT_EQ(userWins.match.winner, MatchWinner::User);
    EXPECT_EQ(userWins.match.endStep, 0);

    spec.bugs[0].position = Vec2(0, 10.5);
    spec.bugs[1].position = Vec2(0, 0);
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::Sumo);
    spec.bugs[1].position = Vec2(-11, 0);
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::Draw);
    // No match without both sides, or without a ring.
    spec.bugs = {bugAt(Behavior::Sumo, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::None);
    spec.ring.reset();
    spec.bugs = {bugAt(Behavior::Idle, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    BugWorld noRing = worldOf(spec);
    EXPECT_EQ(noRing.match.winner, MatchWinner::None);
    EXPECT_EQ(noRing.outStep[1], -1);
}

TEST(BugRing, ASumoBugIgnoresBugsThatAreOutAndStopsPullingOnceOut) {
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Sumo, 0, 0), bugAt(Behavior::Idle, 14, 0)};
    BugWorld world = worldOf(spec);
    ASSERT_EQ(world.outStep[1], 0);
    run(world, spec.params(), 100);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));  // nobody left to fight
}
