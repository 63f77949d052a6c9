// The bug world as a whole: determinism, validation, building, editing, allocation.
// [SECTION] Determinism
// [SECTION] Validation
// [SECTION] Building and editing
// [SECTION] Allocation
// [SECTION] Trigonometry
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/sin_cos.h"
#include "support/alloc_counter.h"
#include "support/bugs_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// A few hundred bugs (enough for the step to share them between threads) of every behaviour,
// in a ring with trees, walking in tripods.
BugWorldSpec busyWorld(std::uint64_t seed = 11) {
    BugWorldSpec base;
    base.ring = Ring{Vec2(0, 0), 35};
    base.trees = {Tree{Vec2(10, 0), 2}, Tree{Vec2(-15, 12), 1}};
    base.gait.coordination = LegCoordination::Tripod;
    base.gait.mapping = SwingMapping::Smoothstep;
    base.seed = seed;
    return randomWorldSpec(base, 300, seed);
}

std::string expectError(const std::optional<FieldError>& error, const std::string& field,
                        const std::string& part) {
    EXPECT_TRUE(error.has_value()) << field;
    if (!error) return "";
    EXPECT_EQ(error->field, field);
    EXPECT_NE(error->message.find(part), std::string::npos)
        << error->message << "\nexpected to contain: " << part;
    return error->message;
}

}  // namespace

// [SECTION] Determinism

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
    // Scratch is not state.
    BugWorld stepped = world;
    run(stepped, spec.params(), 1);
    BugWorld copy = stepped;
    EXPECT_EQ(stateHash(copy), stateHash(stepped));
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

// [SECTION] Validation

TEST(BugValidation, TheDefaultsAreValid) {
    EXPECT_FALSE(validate(BugPhysics{}).has_value());
    EXPECT_FALSE(validate(GaitParams{}).has_value());
    EXPECT_FALSE(validate(BugParams{}).has_value());
    EXPECT_FALSE(validate(BugWorldSpec{}).has_value());
}

TEST(BugValidation, ErrorsNameTheFieldAndTheValidRange) {
    BugPhysics physics;
    physics.repulsionRadius = -1.0;
    EXPECT_EQ(expectError(validate(physics), "physics.repulsion_radius", "found -1"),
              "expected a number from 0.01 to 1000, found -1");
    physics = {};
    physics.attractionGain = std::numeric_limits<double>::quiet_NaN();
    expectError(validate(physics), "physics.attraction_gain", "found nan");
    physics = {};
    physics.linearFriction = std::numeric_limits<double>::infinity();
    expectError(validate(physics), "physics.linear_friction", "found inf");

    GaitParams gait;
    gait.legs = 0;
    EXPECT_EQ(expectError(validate(gait), "gait.legs", "found 0"),
              "expected an integer from 1 to 16, found 0");
    gait = {};
    gait.zoneRadius = 0.0;
    expectError(validate(gait), "gait.zone_radius", "expected a number from 0.01 to 100");
    gait = {};
    gait.mapping = static_cast<SwingMapping>(9);
    expectError(validate(gait), "gait.mapping",
                "unknown swing mapping (value 9); expected one of \"linear\", \"smoothstep\", "
                "\"sine\"");
    gait = {};
    gait.coordination = static_cast<LegCoordination>(3);
    expectError(validate(gait), "gait.coordination", "\"no-neighbour-lift\"");

    BugParams params;
    params.dt = 0.0;
    expectError(validate(params), "dt", "expected a number from 1e-04 to 1, found 0");
    params.dt = 2.0;
    expectError(validate(params), "dt", "found 2");
}

TEST(BugValidation, BugsRingTreesAndSeedAreChecked) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0), bugAt(Behavior::Sumo, 1, 1)};
    spec.bugs[1].mass = 0.0;
    expectError(validate(spec), "bugs[1].mass", "found 0");
    spec.bugs[1].mass = -2.0;
    expectError(validate(spec), "bugs[1].mass", "found -2");
    spec.bugs[1].mass = 1.0;
    spec.bugs[1].behavior = static_cast<Behavior>(99);
    expectError(validate(spec), "bugs[1].behavior",
                "unknown behaviour (value 99); expected one of \"idle\", \"controlled\", "
                "\"aggressive\", \"submissive\", \"sumo\"");
    spec.bugs[1].behavior = Behavior::Controlled;
    spec.bugs[1].position.y = std::numeric_limits<double>::quiet_NaN();
    expectError(validate(spec), "bugs[1].position[1]", "found nan");
    spec.bugs[1].position.y = 0;
    spec.bugs[1].target = Vec2(1, 1);
    spec.bugs[1].waypoints = {Vec2(2, 2)};
    expectError(validate(spec), "bugs[1]", "has both a target and waypoints");
    spec.bugs[1].target.reset();
    spec.bugs[1].waypoints = {Vec2(2, 2), Vec2(2e6, 0)};
    expectError(validate(spec), "bugs[1].waypoints[1][0]", "found 2e+06");
    spec.bugs[1].waypoints.clear();
    spec.bugs[0].heading = std::numeric_limits<double>::infinity();
    expectError(validate(spec), "bugs[0].heading", "found inf");
    spec.bugs[0].heading = 0;

    spec.ring = Ring{Vec2(0, 0), -3};
    expectError(validate(spec), "world.ring.radius", "found -3");
    spec.ring = Ring{Vec2(0, 0), 3};
    spec.trees = {Tree{Vec2(1, 1), 1}, Tree{Vec2(1, 1), -1}};
    expectError(validate(spec), "world.trees[1].radius", "found -1");
    spec.trees.clear();
    spec.seed = std::uint64_t{1} << 60;
    expectError(validate(spec), "seed", "expected an integer from 0 to 9007199254740991");
    spec.seed = 0;
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(BugValidation, AMassTooLightForTheHeadsSpringIsAnError) {
    // dt^2 x attraction_gain < 2 x mass: with dt 1 and gain 1, above 0.5.
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Controlled, 0, 0, 0.0, 0.5)};
    EXPECT_EQ(expectError(validate(spec), "bugs[0].mass", "too light"),
              "too light for a stable head spring: dt^2 x attraction_gain must be below 2 x mass, "
              "so with dt 1 and attraction_gain 1 the mass must be above 0.5; found 0.5");
    spec.bugs[0].mass = 0.51;
    EXPECT_FALSE(validate(spec).has_value());
    spec.dt = 0.5;  // a smaller step allows a lighter bug
    spec.bugs[0].mass = 0.2;
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(BugValidation, StepWorldRefusesInvalidParametersAndLeavesTheWorldUnchanged) {
    const BugWorldSpec spec = busyWorld();
    BugWorld world = worldOf(spec);
    const std::uint64_t before = stateHash(world);
    BugParams params = spec.params();
    params.physics.vicinity = std::numeric_limits<double>::quiet_NaN();
    expectError(stepWorld(world, params), "physics.vicinity", "found nan");
    params = spec.params();
    params.gait.legs = 4;  // the world's bugs have 6
    expectError(stepWorld(world, params), "gait.legs", "call placeFeet");
    EXPECT_EQ(stateHash(world), before);
    // After placeFeet the new leg count steps.
    placeFeet(world, params.gait, 1);
    EXPECT_FALSE(stepWorld(world, params).has_value());
    EXPECT_EQ(world.feet.size(), 4 * world.bugCount());
}

TEST(BugValidation, AnEditedWorldIsCheckedWithTheSameRules) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0)};
    BugWorld world = worldOf(spec);
    EXPECT_FALSE(validate(world, spec.params()).has_value());
    world.bodies[0].mass = 0.0;
    expectError(validate(world, spec.params()), "bugs[0].mass", "found 0");
    world.bodies[0].mass = 1.0;
    world.bodies[0].vx = std::numeric_limits<double>::quiet_NaN();
    expectError(validate(world, spec.params()), "bugs[0]", "must be finite");
}

// [SECTION] Building and editing

TEST(BugWorldBuild, MakeWorldLaysOutBodiesTargetsAndFeet) {
    BugWorldSpec spec;
    BugSpec a = bugAt(Behavior::Controlled, 1, 2, 0.5);
    a.waypoints = {Vec2(5, 5), Vec2(6, 6)};
    BugSpec b = bugAt(Behavior::Controlled, -1, 0);
    b.target = Vec2(-9, 0);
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

// [SECTION] Trigonometry

TEST(BugTrig, SinCosAgreesWithTheCLibraryToAUnitInTheLastPlace) {
    Random rng(77);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        // Mostly headings in [-pi, pi], some anywhere up to 1e5, some tiny, some near k pi/2.
        double a = rng.uniform(-kPi, kPi);
        if (i % 7 == 0) a = rng.uniform(-1e5, 1e5);
        if (i % 11 == 0) a = rng.uniform(-1e-8, 1e-8);
        if (i % 13 == 0) a = (i % 8) * kPi / 2 + rng.uniform(-1e-12, 1e-12);
        const SinCos sc = sinCos(a);
        const double ds = std::abs(sc.sin - std::sin(a)), dc = std::abs(sc.cos - std::cos(a));
        worst = std::max({worst, ds, dc});
        ASSERT_LE(ds, 2.3e-16) << a;
        ASSERT_LE(dc, 2.3e-16) << a;
        ASSERT_LE(sc.sin * sc.sin + sc.cos * sc.cos, 1 + 5e-16);
    }
    EXPECT_GT(worst, 0.0);  // it is not the C library
    EXPECT_EQ(sinCos(0.0).cos, 1.0);
    EXPECT_EQ(sinCos(0.0).sin, 0.0);
    EXPECT_EQ(sinCos(1e300).sin, std::sin(1e300));  // beyond its range: the C library's
    EXPECT_EQ(sinCos(-kPi / 2).sin, -1.0);
}
