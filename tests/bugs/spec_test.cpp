// Validation of bug worlds (bugs/spec.h): the defaults are valid, and every error names its field
// and the valid range, for specs, for the step's parameters and for an edited world.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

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
    spec.bugs[0].steering = static_cast<SteeringMode>(7);
    EXPECT_EQ(expectError(validate(spec), "bugs[0].steering", "value 7"),
              "unknown steering mode (value 7); expected one of \"guided\", \"spring\"");
    spec.bugs[0].steering = SteeringMode::Spring;  // kept by an idle bug: valid
    EXPECT_FALSE(validate(spec).has_value());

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
    world.bodies[0].vx = 0.0;
    world.steering[0].mode = static_cast<SteeringMode>(2);
    expectError(validate(world, spec.params()), "bugs[0].steering", "unknown steering mode");
}

TEST(BugValidation, APathNeedsTwoKeyPosesInRangeAndIsTheBugsOnlyGoal) {
    BugWorldSpec spec;
    BugSpec walker = bugAt(Behavior::Controlled, 0, 0);
    walker.path = BugPath{{PathKeyPose{Vec2(0, 0), 0.0}, PathKeyPose{Vec2(5, 0), 1.0}}, true, 0.3};
    spec.bugs = {bugAt(Behavior::Idle, 9, 9), walker};
    EXPECT_FALSE(validate(spec).has_value());
    BugPath& path = *spec.bugs[1].path;
    path.keyPoses.pop_back();
    EXPECT_EQ(expectError(validate(spec), "bugs[1].path.keyposes", "found 1"),
              "expected at least 2 key poses [x, y, heading], found 1");
    path.keyPoses = {PathKeyPose{Vec2(0, 0), 0.0}, PathKeyPose{Vec2(0, 0), 2e6}};
    expectError(validate(spec), "bugs[1].path.keyposes[1][2]",
                "expected a number from -1e+06 to 1e+06, found 2e+06");
    path.keyPoses[1] = PathKeyPose{Vec2(0, -2e6), 0.0};
    expectError(validate(spec), "bugs[1].path.keyposes[1][1]", "found -2e+06");
    path.keyPoses[1] = PathKeyPose{Vec2(std::numeric_limits<double>::quiet_NaN(), 0), 0.0};
    expectError(validate(spec), "bugs[1].path.keyposes[1][0]", "found nan");
    path.keyPoses[1] = PathKeyPose{Vec2(4, 4), 0.0};
    path.speed = 0.0;
    expectError(validate(spec), "bugs[1].path.speed",
                "expected a number from 0.001 to 1000, found 0");
    path.speed = 0.2;
    EXPECT_FALSE(validate(spec).has_value());
    spec.bugs[1].target = Vec2(1, 1);
    expectError(validate(spec), "bugs[1]", "has both a path and a target; expected one of them");
    spec.bugs[1].target.reset();
    spec.bugs[1].waypoints = {Vec2(1, 1)};
    expectError(validate(spec), "bugs[1]", "has both a path and waypoints; expected one of them");
    spec.bugs[1].waypoints.clear();
    // Kept by a bug that is not controlled: valid (the preset warns).
    spec.bugs[1].behavior = Behavior::Sumo;
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(BugValidation, ARecordingDrivesAControlledBugWithoutAPath) {
    BugWorldSpec spec;
    BugSpec walker = bugAt(Behavior::Controlled, 0, 0);
    walker.path = BugPath{{PathKeyPose{Vec2(0, 0), 0.0}, PathKeyPose{Vec2(5, 0), 0.0}}};
    spec.bugs = {bugAt(Behavior::Controlled, 9, 9), bugAt(Behavior::Sumo, -9, 9), walker};
    spec.recording = BugRecording{0, {Vec2(1, 2), std::nullopt, Vec2(1.5, 2.1)}};
    EXPECT_FALSE(validate(spec).has_value());
    spec.recording->bug = 3;
    EXPECT_EQ(expectError(validate(spec), "recording.bug", "found 3"),
              "expected the id of one of the 3 bugs, 0 to 2, found 3");
    spec.recording->bug = 1;
    EXPECT_EQ(expectError(validate(spec), "recording.bug", "sumo"),
              "expected a controlled bug; bug 1 is \"sumo\"");
    spec.recording->bug = 2;
    expectError(validate(spec), "recording.bug",
                "expected a bug without a path; bug 2 follows one");
    spec.recording->bug = 0;
    spec.recording->targets[2] = Vec2(1.5, 3e6);
    expectError(validate(spec), "recording.targets[2][1]", "found 3e+06");
    spec.recording->targets[2] = std::nullopt;
    EXPECT_FALSE(validate(spec).has_value());
    spec.recording->targets.clear();  // an empty recording replays nothing
    EXPECT_FALSE(validate(spec).has_value());
    spec.bugs.clear();
    expectError(validate(spec), "recording.bug", "the world has none");
}

TEST(BugValidation, ARandomWorldHasNoRecording) {
    BugWorldSpec base;
    base.bugs = {bugAt(Behavior::Controlled, 0, 0)};
    base.recording = BugRecording{0, {Vec2(1, 1)}};
    const BugWorldSpec random = randomWorldSpec(base, 20, 3);
    EXPECT_FALSE(random.recording.has_value());
    EXPECT_EQ(random.bugs.size(), 20u);
    EXPECT_FALSE(validate(random).has_value());
}
