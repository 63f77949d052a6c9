// Determinism: the same world gives the same state hash on every run and on one or two threads,
// the hash (bugs/hash.cpp) sees every part of the state, and random worlds follow their seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "bugs/random_world.h"
#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

TEST(BugDeterminism, TheSameWorldGivesTheSameStateHashOnEveryRun) {
    const BugWorldSpec spec = busyWorld();
    BugWorld first = worldOf(spec), second = worldOf(spec);
    run(first, spec.params(), 600);
    run(second, spec.params(), 600);
    EXPECT_EQ(stateHash(first), stateHash(second));
    EXPECT_NE(stateHash(first), stateHash(worldOf(spec)));  // and the world did change
}

TEST(BugDeterminism, OneAndTwoThreadsGiveBitIdenticalWorlds) {
    const BugWorldSpec spec = busyWorld(12);
    BugWorld one = worldOf(spec), two = worldOf(spec);
    StepOptions single, dual;
    single.threads = 1;
    dual.threads = 2;
    for (int chunk = 0; chunk < 6; ++chunk) {
        run(one, spec.params(), 100, single);
        run(two, spec.params(), 100, dual);
        ASSERT_EQ(stateHash(one), stateHash(two)) << "after step " << one.step;
    }
}

TEST(BugDeterminism, TheHashSeesEveryPartOfTheState) {
    const BugWorldSpec spec = busyWorld();
    const BugWorld world = worldOf(spec);
    const std::uint64_t h = stateHash(world);
    const auto changed = [&](auto edit) {
        BugWorld copy = world;
        edit(copy);
        return stateHash(copy) != h;
    };
    EXPECT_TRUE(changed([](BugWorld& w) { w.bodies[7].x = std::nextafter(w.bodies[7].x, 1e9); }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.bodies[7].omega = -0.0; }));  // the sign bit
    EXPECT_TRUE(changed([](BugWorld& w) { w.steering[3].guideY += 1; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.outStep[5] = 99; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.feet[40].z = 0.5; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.swings[40].elapsed = 0.5; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.step = 1; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.match.winner = MatchWinner::Draw; }));
    EXPECT_TRUE(changed([](BugWorld& w) { w.steering[3].mode = SteeringMode::Spring; }));
    // Scratch is not state.
    BugWorld stepped = world;
    run(stepped, spec.params(), 1);
    BugWorld copy = stepped;
    EXPECT_EQ(stateHash(copy), stateHash(stepped));
}

TEST(BugDeterminism, GuidedWorldsHashAsBeforeTheSteeringModeWasAdded) {
    // Hashes computed before BugSteering::mode existed: a field added after version 1 is hashed
    // only when it differs from its default, so every guided world keeps its hash.
    const BugWorldSpec busy = busyWorld();
    BugWorld world = worldOf(busy);
    run(world, busy.params(), 300);
    EXPECT_EQ(stateHash(world), 0xce62c8bf5bba4c58ULL);

    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0, 0), 20};
    BugSpec a = bugAt(Behavior::Controlled, 0, 0, 0.3);
    a.target = Vec2(8, 5);
    BugSpec b = bugAt(Behavior::Controlled, -6, 2, 1.0);
    b.waypoints = {Vec2(5, 5), Vec2(-5, 5), Vec2(0, -6)};
    spec.bugs = {a, b, bugAt(Behavior::Sumo, 9, -3, 2.0), bugAt(Behavior::Aggressive, -9, -3, 0.0)};
    BugWorld guided = worldOf(spec);
    run(guided, spec.params(), 200);
    EXPECT_EQ(stateHash(guided), 0x36756aaa6537f4dfULL);
    // The same world with spring steering is another world, and its hash says so.
    spec.bugs[0].steering = SteeringMode::Spring;
    BugWorld spring = worldOf(spec);
    run(spring, spec.params(), 200);
    EXPECT_NE(stateHash(spring), stateHash(guided));
}

TEST(BugDeterminism, RandomWorldsAreTheSameForTheSameSeed) {
    const BugWorldSpec a = randomWorldSpec(BugWorldSpec{}, 500, 42);
    EXPECT_EQ(a, randomWorldSpec(BugWorldSpec{}, 500, 42));
    EXPECT_NE(a, randomWorldSpec(BugWorldSpec{}, 500, 43));
    EXPECT_FALSE(validate(a).has_value());
    int counts[5] = {};
    for (const BugSpec& bug : a.bugs) {
        ++counts[static_cast<int>(bug.behavior)];
        EXPECT_LE(std::abs(bug.position.x), 0.5 * std::sqrt(20.0 * 500));
        EXPECT_EQ(bug.target.has_value(), bug.behavior == Behavior::Controlled);
    }
    // 40 % controlled, 20 % aggressive, 20 % submissive, 10 % sumo, 10 % idle, roughly.
    EXPECT_NEAR(counts[static_cast<int>(Behavior::Controlled)], 200, 40);
    EXPECT_NEAR(counts[static_cast<int>(Behavior::Sumo)], 50, 25);
}
