// The "bugs" section of a preset (preset/bugs_section.cpp): fields and defaults, the section rules
// (a preset holds a motion, bugs or both), errors with their JSON paths, warnings, and bit-exact
// round trips.
// [SECTION] Reading
// [SECTION] Errors
// [SECTION] Warnings
// [SECTION] Writing and round trips
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "preset/preset.h"
#include "support/preset_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// A preset whose only section is the given bugs section.
std::string withBugs(const std::string& section) {
    return R"({"format": "motionlab-preset", "version": 1, "name": "b", "bugs": )" + section + "}";
}

const BugWorldSpec& bugsOf(const PresetLoadResult& r) {
    static const BugWorldSpec empty;
    EXPECT_TRUE(r.ok()) << (r.error ? r.error->toString() : "");
    if (!r.ok() || !r.preset->bugs) return empty;
    return *r.preset->bugs;
}

constexpr const char* kExample = R"({
  "format": "motionlab-preset",
  "version": 1,
  "name": "sumo",
  "bugs": {
    "world": {
      "ring": {"centre": [1.5, -2.0], "radius": 14.0},
      "trees": [{"position": [5.0, 5.0], "radius": 1.5}]
    },
    "physics": {"repulsion_radius": 4.5, "attraction_gain": 0.8, "sumo_pull": 0.4,
                "linear_friction": 0.12, "guide_speed": 0.25},
    "gait": {"legs": 8, "zone_radius": 0.6, "mapping": "sine", "coordination": "tripod"},
    "bugs": [
      {"behavior": "controlled", "mass": 1.0, "position": [0.0, -6.0], "heading": 1.5707963267948966,
       "waypoints": [[0.0, 6.0], [-6.0, 0.0]]},
      {"behavior": "sumo", "position": [0.0, 6.0], "heading": -1.5707963267948966},
      {"behavior": "controlled", "position": [3.0, 3.0], "target": [-3.0, -3.0]}
    ],
    "seed": 42,
    "dt": 0.5
  }
})";

}  // namespace

// [SECTION] Reading

TEST(PresetBugs, ReadsEveryFieldOfTheExample) {
    const PresetLoadResult r = parse(kExample);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_FALSE(r.preset->hasMotion());
    const BugWorldSpec& b = bugsOf(r);
    ASSERT_TRUE(b.ring.has_value());
    EXPECT_EQ(b.ring->center, Vec2(1.5, -2.0));
    EXPECT_EQ(b.ring->radius, 14.0);
    ASSERT_EQ(b.trees.size(), 1u);
    EXPECT_EQ(b.trees[0], (Tree{Vec2(5.0, 5.0), 1.5}));
    EXPECT_EQ(b.physics.repulsionRadius, 4.5);
    EXPECT_EQ(b.physics.attractionGain, 0.8);
    EXPECT_EQ(b.physics.sumoPull, 0.4);
    EXPECT_EQ(b.physics.linearFriction, 0.12);
    EXPECT_EQ(b.physics.guideSpeed, 0.25);
    EXPECT_EQ(b.physics.attractionRadius, BugPhysics{}.attractionRadius);  // not given
    EXPECT_EQ(b.gait.legs, 8);
    EXPECT_EQ(b.gait.zoneRadius, 0.6);
    EXPECT_EQ(b.gait.mapping, SwingMapping::Sine);
    EXPECT_EQ(b.gait.coordination, LegCoordination::Tripod);
    EXPECT_EQ(b.gait.hipRadius, GaitParams{}.hipRadius);
    ASSERT_EQ(b.bugs.size(), 3u);
    EXPECT_EQ(b.bugs[0].behavior, Behavior::Controlled);
    EXPECT_EQ(b.bugs[0].position, Vec2(0.0, -6.0));
    EXPECT_EQ(b.bugs[0].heading, kPi / 2);
    EXPECT_EQ(b.bugs[0].waypoints, (std::vector<Vec2>{Vec2(0, 6), Vec2(-6, 0)}));
    EXPECT_FALSE(b.bugs[0].target.has_value());
    EXPECT_EQ(b.bugs[1].behavior, Behavior::Sumo);
    EXPECT_EQ(b.bugs[1].mass, kDefaultSumoMass);  // heavier by default
    EXPECT_EQ(b.bugs[2].mass, kDefaultMass);
    EXPECT_EQ(b.bugs[2].target, Vec2(-3.0, -3.0));
    EXPECT_EQ(b.seed, 42u);
    EXPECT_EQ(b.dt, 0.5);
}

TEST(PresetBugs, ReadsPathsAndRecordings) {
    const PresetLoadResult r = parse(withBugs(R"({
        "bugs": [
          {"behavior": "controlled", "position": [0, 0], "steering": "spring",
           "path": {"keyposes": [[0, 0, 0], [4, 0, 1.5707963267948966], [4, 4, 3.0]],
                    "closed": true, "speed": 0.25}},
          {"behavior": "controlled", "position": [9, 0]}
        ],
        "recording": {"bug": 1, "targets": [[1, 2], null, [1.5, 2.1]]}})"));
    const BugWorldSpec& b = bugsOf(r);
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_EQ(b.bugs.size(), 2u);
    EXPECT_EQ(b.bugs[0].steering, SteeringMode::Spring);
    ASSERT_TRUE(b.bugs[0].path.has_value());
    const BugPath& path = *b.bugs[0].path;
    EXPECT_EQ(path.keyPoses, (std::vector<PathKeyPose>{
                                 {Vec2(0, 0), 0.0}, {Vec2(4, 0), kPi / 2}, {Vec2(4, 4), 3.0}}));
    EXPECT_TRUE(path.closed);
    EXPECT_EQ(path.speed, 0.25);
    EXPECT_FALSE(b.bugs[1].path.has_value());
    ASSERT_TRUE(b.recording.has_value());
    EXPECT_EQ(b.recording->bug, 1u);
    EXPECT_EQ(b.recording->targets,
              (std::vector<std::optional<Vec2>>{Vec2(1, 2), std::nullopt, Vec2(1.5, 2.1)}));
}

TEST(PresetBugs, AnEmptySectionIsTheDefaultWorld) {
    const PresetLoadResult r = parse(withBugs("{}"));
    const BugWorldSpec& b = bugsOf(r);
    EXPECT_EQ(b, BugWorldSpec{});
    EXPECT_FALSE(b.ring.has_value());
    EXPECT_TRUE(b.bugs.empty());
}

TEST(PresetBugs, APresetHoldsAMotionBugsOrBoth) {
    const std::string motion =
        R"("motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                   {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]})";
    const std::string bugs = R"("bugs": {"bugs": [{"behavior": "idle", "position": [0, 0]}]})";
    const std::string header = R"({"format": "motionlab-preset", "version": 1, )";
    const PresetLoadResult onlyMotion = parse(header + motion + "}");
    ASSERT_TRUE(onlyMotion.ok());
    EXPECT_TRUE(onlyMotion.preset->hasMotion());
    EXPECT_FALSE(onlyMotion.preset->bugs.has_value());
    const PresetLoadResult onlyBugs = parse(header + bugs + "}");
    ASSERT_TRUE(onlyBugs.ok());
    EXPECT_FALSE(onlyBugs.preset->hasMotion());
    EXPECT_EQ(onlyBugs.preset->bugs->bugs.size(), 1u);
    const PresetLoadResult both = parse(header + motion + ", " + bugs + "}");
    ASSERT_TRUE(both.ok());
    EXPECT_TRUE(both.preset->hasMotion());
    EXPECT_TRUE(both.preset->bugs.has_value());
    expectError(parse(header + R"("name": "x"})"), "motion",
                {"missing field", "expected an object", "\"bugs\" section"});
}

// [SECTION] Errors

TEST(PresetBugs, ErrorsNameTheFieldAndWhatWasExpected) {
    struct Case {
        std::string section, path, expected;
    };
    const std::vector<Case> cases = {
        {"[]", "bugs", "expected an object, found an empty array"},
        {R"({"world": {"ring": {"radius": 3}}})", "bugs.world.ring.centre",
         "missing field; expected an array of 2 numbers [x, y]"},
        {R"({"world": {"ring": {"centre": [0, 0], "radius": -1}}})", "bugs.world.ring.radius",
         "expected a number from 0.01 to 1e+06, found the number -1"},
        {R"({"world": {"trees": [{"position": [1], "radius": 1}]}})",
         "bugs.world.trees[0].position",
         "expected an array of 2 numbers [x, y], found an array of 1 element"},
        {R"({"world": {"trees": [{"position": [1, 2]}]}})", "bugs.world.trees[0].radius",
         "missing field; expected a number"},
        {R"({"world": {"trees": {}}})", "bugs.world.trees", "expected an array, found an object"},
        {R"({"physics": {"repulsion_radius": "5"}})", "bugs.physics.repulsion_radius",
         "expected a number from 0.01 to 1000, found the string \"5\""},
        {R"({"physics": {"attraction_gain": -1}})", "bugs.physics.attraction_gain",
         "expected a number from 0 to 100, found the number -1"},
        {R"({"physics": {"vicinity": 1e999}})", "bugs.physics.vicinity", "too large for a double"},
        {R"({"gait": {"legs": 0}})", "bugs.gait.legs",
         "expected an integer from 1 to 16, found the number 0"},
        {R"({"gait": {"legs": 6.5}})", "bugs.gait.legs", "expected an integer from 1 to 16"},
        {R"({"gait": {"mapping": "ease"}})", "bugs.gait.mapping",
         R"(expected one of "linear", "smoothstep", "sine", found "ease")"},
        {R"({"gait": {"coordination": "no-neighbor-lift"}})", "bugs.gait.coordination",
         R"(expected one of "independent", "no-neighbour-lift", "tripod", found "no-neighbor-lift")"},
        {R"({"bugs": [{"position": [0, 0]}]})", "bugs.bugs[0].behavior",
         "missing field; expected a behaviour name"},
        {R"({"bugs": [{"behavior": "kamikaze", "position": [0, 0]}]})", "bugs.bugs[0].behavior",
         R"(expected one of "idle", "controlled", "aggressive", "submissive", "sumo", found "kamikaze")"},
        {R"({"bugs": [{"behavior": "idle", "position": [0, 0], "mass": 0}]})", "bugs.bugs[0].mass",
         "expected a number from 0.001 to 1e+06, found the number 0"},
        {R"({"bugs": [{"behavior": "idle", "position": [0, 0]}, {"behavior": "idle"}]})",
         "bugs.bugs[1].position", "missing field; expected an array of 2 numbers [x, y]"},
        {R"({"bugs": [{"behavior": "idle", "position": [0, 2e6]}]})", "bugs.bugs[0].position[1]",
         "expected a number from -1e+06 to 1e+06, found the number 2000000"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "target": [1, 1],
                       "waypoints": [[2, 2]]}]})",
         "bugs.bugs[0]", "has both a target and waypoints; expected one of them"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "waypoints": []}]})",
         "bugs.bugs[0].waypoints", "expected at least 1 waypoint [x, y], found none"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "waypoints": [[0, 0], [1]]}]})",
         "bugs.bugs[0].waypoints[1]", "expected an array of 2 numbers [x, y]"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "steering": "raw"}]})",
         "bugs.bugs[0].steering", R"(expected one of "guided", "spring", found "raw")"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "steering": 1}]})",
         "bugs.bugs[0].steering", "expected a string, found the number 1"},
        // Paths.
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0]]}}]})",
         "bugs.bugs[0].path.keyposes", "expected at least 2 key poses [x, y, heading], found 1"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "path": {}}]})",
         "bugs.bugs[0].path.keyposes",
         "missing field; expected an array of at least 2 key poses [x, y, heading]"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0], [1, 2]]}}]})",
         "bugs.bugs[0].path.keyposes[1]",
         "expected an array of 3 numbers [x, y, heading], found an array of 2 elements"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3e6]]}}]})",
         "bugs.bugs[0].path.keyposes[1][2]",
         "expected a number from -1e+06 to 1e+06, found the number 3000000"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3]], "speed": 0}}]})",
         "bugs.bugs[0].path.speed", "expected a number from 0.001 to 1000, found the number 0"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3]], "closed": "yes"}}]})",
         "bugs.bugs[0].path.closed", "expected a boolean (true or false)"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "target": [1, 1],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3]]}}]})",
         "bugs.bugs[0]", "has both a path and a target; expected one of them"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "waypoints": [[1, 1]],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3]]}}]})",
         "bugs.bugs[0]", "has both a path and waypoints; expected one of them"},
        // Recordings.
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]},
                      {"behavior": "sumo", "position": [5, 0]}],
             "recording": {"bug": 1, "targets": []}})",
         "bugs.recording.bug", R"(expected a controlled bug; bug 1 is "sumo")"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]}],
             "recording": {"bug": 2, "targets": []}})",
         "bugs.recording.bug", "expected the id of one of the 1 bugs, 0 to 0, found 2"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]}],
             "recording": {"bug": -1, "targets": []}})",
         "bugs.recording.bug", "expected an integer from 0 to 999999, found the number -1"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0],
                       "path": {"keyposes": [[0, 0, 0], [1, 2, 3]]}}],
             "recording": {"bug": 0, "targets": []}})",
         "bugs.recording.bug", "expected a bug without a path; bug 0 follows one"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]}],
             "recording": {"bug": 0}})",
         "bugs.recording.targets",
         "missing field; expected an array of targets, one a step, each [x, y] or null"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]}],
             "recording": {"bug": 0, "targets": [[1, 2], "here"]}})",
         "bugs.recording.targets[1]", "expected an array of 2 numbers [x, y], found the string"},
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0]}],
             "recording": {"bug": 0, "targets": [null, null, [-2e6, 0]]}})",
         "bugs.recording.targets[2][0]", "expected a number from -1e+06 to 1e+06"},
        {R"({"recording": []})", "bugs.recording", "expected an object, found an empty array"},
        {R"({"bugs": {}})", "bugs.bugs", "expected an array, found an object"},
        {R"({"seed": -1})", "bugs.seed", "expected an integer from 0 to 9007199254740991"},
        {R"({"seed": 9007199254740992})", "bugs.seed",
         "expected an integer from 0 to 9007199254740991"},
        {R"({"seed": 1.5})", "bugs.seed", "found the number 1.5"},
        {R"({"dt": 0})", "bugs.dt", "expected a number from 1e-04 to 1, found the number 0"},
        {R"({"dt": 1.5})", "bugs.dt", "found the number 1.5"},
        // The rule that joins fields: mass against dt and the attraction gain.
        {R"({"bugs": [{"behavior": "controlled", "position": [0, 0], "mass": 0.4}]})",
         "bugs.bugs[0].mass",
         "too light for a stable head spring: dt^2 x attraction_gain must be below 2 x mass, so "
         "with dt 1 and attraction_gain 1 the mass must be above 0.5; found 0.4"},
        {R"({"dt": 0.5, "physics": {"attraction_gain": 4}, "bugs": [{"behavior": "idle",
             "position": [0, 0], "mass": 0.5}]})",
         "bugs.bugs[0].mass", "the mass must be above 0.5; found 0.5"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.section);
        expectError(parse(withBugs(c.section)), c.path, {c.expected});
    }
}

// [SECTION] Warnings

TEST(PresetBugs, UnknownFieldsAreWarningsThatListTheKnownOnes) {
    const PresetLoadResult r = parse(withBugs(R"({
        "colour": 1,
        "world": {"ring": {"centre": [0, 0], "radius": 5, "center": [1, 1]}, "mud": true,
                  "trees": [{"position": [0, 0], "radius": 1, "kind": "oak"}]},
        "physics": {"repulsionRadius": 4},
        "gait": {"feet": 6},
        "bugs": [{"behavior": "idle", "position": [0, 0], "speed": 2}]})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    std::vector<std::string> paths;
    for (const PresetDiagnostic& w : r.warnings)
        paths.push_back(w.path);
    EXPECT_EQ(paths,
              (std::vector<std::string>{"bugs.world.ring.center", "bugs.world.trees[0].kind",
                                        "bugs.world.mud", "bugs.physics.repulsionRadius",
                                        "bugs.gait.feet", "bugs.bugs[0].speed", "bugs.colour"}));
    EXPECT_EQ(r.warnings[0].message,
              "unknown field, ignored; the fields known here are centre, radius");
    EXPECT_TRUE(contains(r.warnings[3].message, "repulsion_radius, repulsion_gain"))
        << r.warnings[3].message;
    EXPECT_TRUE(contains(r.warnings[4].message, "legs, hip_radius")) << r.warnings[4].message;
    EXPECT_EQ(
        r.warnings[6].message,
        "unknown field, ignored; the fields known here are world, physics, gait, bugs, seed, dt, "
        "recording");
}

TEST(PresetBugs, ATargetOnABugThatIsNotControlledIsKeptWithAWarning) {
    const PresetLoadResult r = parse(withBugs(R"({"bugs": [
        {"behavior": "sumo", "position": [0, 0], "target": [4, 4]},
        {"behavior": "idle", "position": [9, 0], "waypoints": [[1, 1]]}]})"));
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0].path, "bugs.bugs[0].target");
    EXPECT_EQ(r.warnings[0].message,
              "used only by controlled bugs; \"sumo\" ignores it (the value is kept)");
    EXPECT_EQ(r.warnings[1].path, "bugs.bugs[1].waypoints");
    EXPECT_EQ(r.preset->bugs->bugs[0].target, Vec2(4, 4));
}

TEST(PresetBugs, APathOnABugThatIsNotControlledIsKeptWithAWarning) {
    const PresetLoadResult r = parse(withBugs(R"({"bugs": [
        {"behavior": "idle", "position": [0, 0],
         "path": {"keyposes": [[0, 0, 0], [4, 0, 1]], "speed": 0.5, "loop": true}}]})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0].path, "bugs.bugs[0].path.loop");
    EXPECT_EQ(r.warnings[0].message,
              "unknown field, ignored; the fields known here are keyposes, closed, speed");
    EXPECT_EQ(r.warnings[1].path, "bugs.bugs[0].path");
    EXPECT_EQ(r.warnings[1].message,
              "used only by controlled bugs; \"idle\" ignores it (the value is kept)");
    const BugPath& path = r.preset->bugs->bugs[0].path.value();
    EXPECT_EQ(path.keyPoses.size(), 2u);
    EXPECT_FALSE(path.closed);  // the default
    EXPECT_EQ(path.speed, 0.5);
}

TEST(PresetBugs, ASteeringModeOnABugThatIsNotControlledIsKeptWithAWarning) {
    const PresetLoadResult r = parse(withBugs(R"({"bugs": [
        {"behavior": "controlled", "position": [0, 0], "steering": "spring"},
        {"behavior": "aggressive", "position": [9, 0], "steering": "spring"},
        {"behavior": "controlled", "position": [0, 9], "steering": "guided"}]})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "bugs.bugs[1].steering");
    EXPECT_EQ(r.warnings[0].message,
              "used only by controlled bugs; \"aggressive\" ignores it (the value is kept)");
    EXPECT_EQ(r.preset->bugs->bugs[0].steering, SteeringMode::Spring);
    EXPECT_EQ(r.preset->bugs->bugs[1].steering, SteeringMode::Spring);
    EXPECT_EQ(r.preset->bugs->bugs[2].steering, SteeringMode::Guided);
}

// [SECTION] Writing and round trips

TEST(PresetBugs, WritesEveryFieldInTheDocumentedOrder) {
    Preset preset;
    preset.name = "w";
    preset.bugs = BugWorldSpec{};
    preset.bugs->ring = Ring{Vec2(0, 0), 12};
    BugSpec bug;
    bug.behavior = Behavior::Controlled;
    bug.target = Vec2(1, 2);
    preset.bugs->bugs = {bug};
    const std::string text = serializePreset(preset);
    EXPECT_FALSE(contains(text, "\"motion\""));  // no key poses: no motion section
    EXPECT_TRUE(contains(text, R"(  "bugs": {
    "world": {
      "ring": {
        "centre": [0.0, 0.0],
        "radius": 12.0
      },
      "trees": []
    },
    "physics": {
      "repulsion_radius": 5.0,
      "repulsion_gain": 1.0,
      "attraction_radius": 3.0,
      "attraction_gain": 1.0,
      "linear_friction": 0.1,
      "angular_friction": 0.05,
      "vicinity": 10.0,
      "follow_gap": 0.0,
      "sumo_pull": 0.3,
      "guide_speed": 0.2,
      "chase_speed": 0.3,
      "guide_lead": 2.0,
      "waypoint_reach": 1.0
    },
    "gait": {
      "legs": 6,
      "hip_radius": 0.8,
      "rest_radius": 1.8,
      "zone_radius": 0.5,
      "step_height": 0.3,
      "gravity": 0.1,
      "swing_speed": 0.25,
      "mapping": "linear",
      "coordination": "independent"
    },
    "bugs": [
      {
        "behavior": "controlled",
        "mass": 1.0,
        "position": [0.0, 0.0],
        "heading": 0.0,
        "target": [1.0, 2.0]
      }
    ],
    "seed": 0,
    "dt": 1.0
  }
}
)")) << text;
}

TEST(PresetBugs, SteeringIsWrittenOnlyWhenItIsSpring) {
    Preset preset;
    preset.bugs = BugWorldSpec{};
    BugSpec guided;
    guided.behavior = Behavior::Controlled;
    BugSpec spring = guided;
    spring.steering = SteeringMode::Spring;
    spring.target = Vec2(1, 2);
    preset.bugs->bugs = {guided, spring};
    const std::string text = serializePreset(preset);
    EXPECT_TRUE(contains(text, R"(        "heading": 0.0
      },)"))
        << text;  // the guided bug: no steering field
    EXPECT_TRUE(contains(text, R"(        "heading": 0.0,
        "steering": "spring",
        "target": [1.0, 2.0])"))
        << text;
    const PresetLoadResult back = parse(text);
    ASSERT_TRUE(back.ok()) << back.error->toString();
    EXPECT_EQ(*back.preset->bugs, *preset.bugs);
}

TEST(PresetBugs, PathsAndRecordingsAreWrittenOnlyWhenSetAndRoundTripBitExact) {
    Preset preset;
    preset.bugs = BugWorldSpec{};
    BugSpec walker;
    walker.behavior = Behavior::Controlled;
    walker.steering = SteeringMode::Spring;
    walker.path = BugPath{{PathKeyPose{Vec2(0.1, -0.0), 1.0 / 3.0},
                           PathKeyPose{Vec2(4, 5e-324), kPi}, PathKeyPose{Vec2(-1e6, 1e6), -1e6}},
                          true,
                          0.1 + 0.2};
    BugSpec steered;
    steered.behavior = Behavior::Controlled;
    steered.position = Vec2(9, 0);
    preset.bugs->bugs = {walker, steered};
    preset.bugs->recording =
        BugRecording{1, {Vec2(1, 2), std::nullopt, Vec2(1.0 / 7.0, -0.0), std::nullopt}};
    const std::string text = serializePreset(preset);
    EXPECT_TRUE(contains(text, R"(        "heading": 0.0,
        "steering": "spring",
        "path": {
          "keyposes": [
            [0.1, -0.0, 0.3333333333333333],
            [4.0, 5e-324, 3.141592653589793],
            [-1000000.0, 1000000.0, -1000000.0]
          ],
          "closed": true,
          "speed": 0.30000000000000004
        }
      },)"))
        << text;
    EXPECT_TRUE(contains(text, R"(    "dt": 1.0,
    "recording": {
      "bug": 1,
      "targets": [
        [1.0, 2.0],
        null,
        [0.14285714285714285, -0.0],
        null
      ]
    }
  }
}
)")) << text;
    const PresetLoadResult back = parse(text);
    ASSERT_TRUE(back.ok()) << back.error->toString();
    EXPECT_TRUE(back.warnings.empty());
    EXPECT_EQ(*back.preset->bugs, *preset.bugs);
    EXPECT_EQ(serializePreset(*back.preset), text);
    const PathKeyPose& k = back.preset->bugs->bugs[0].path->keyPoses[0];
    EXPECT_EQ(std::bit_cast<std::uint64_t>(k.position.y), std::bit_cast<std::uint64_t>(-0.0));
    // Without them, none of the three fields is written.
    preset.bugs->bugs[0].path.reset();
    preset.bugs->bugs[0].steering = SteeringMode::Guided;
    preset.bugs->recording.reset();
    const std::string plain = serializePreset(preset);
    for (const char* field : {"\"steering\"", "\"path\"", "\"recording\"", "\"keyposes\""})
        EXPECT_FALSE(contains(plain, field)) << field;
}

TEST(PresetBugs, ShippedPresetsWriteNoneOfTheFieldsTheyDoNotUse) {
    for (const std::filesystem::directory_entry& e :
         std::filesystem::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        const PresetLoadResult r = loadPreset(e.path());
        ASSERT_TRUE(r.ok()) << r.error->toString();
        if (!r.preset->bugs) continue;
        const BugWorldSpec& b = *r.preset->bugs;
        const std::string text = serializePreset(*r.preset);
        const bool spring = std::any_of(b.bugs.begin(), b.bugs.end(), [](const BugSpec& bug) {
            return bug.steering == SteeringMode::Spring;
        });
        const bool paths = std::any_of(b.bugs.begin(), b.bugs.end(),
                                       [](const BugSpec& bug) { return bug.path.has_value(); });
        EXPECT_EQ(contains(text, "\"steering\""), spring) << e.path();
        EXPECT_EQ(contains(text, "\"path\""), paths) << e.path();
        EXPECT_EQ(contains(text, "\"recording\""), b.recording.has_value()) << e.path();
    }
}

TEST(PresetBugs, RoundTripIsBitExactForRandomWorlds) {
    test::Random rng(99);
    const auto any = [&](ValueRange r) {
        // Across magnitudes: sometimes an end of the range, sometimes tiny or awkward digits.
        const double u = rng.uniform(0, 1);
        if (u < 0.1) return r.lo;
        if (u < 0.2) return r.hi;
        return r.lo + (r.hi - r.lo) * rng.uniform(0, 1) * rng.uniform(0, 1);
    };
    for (int round = 0; round < 30; ++round) {
        Preset preset;
        BugWorldSpec spec;
        for (const auto& field : kPhysicsFields)
            spec.physics.*field.member = any(field.range);
        spec.physics.attractionGain = rng.uniform(0, 1);
        for (const auto& field : kGaitFields)
            spec.gait.*field.member = any(field.range);
        spec.gait.legs = 1 + round % bug_limits::kMaxLegs;
        spec.gait.mapping = kSwingMappings[round % 3];
        spec.gait.coordination = kLegCoordinations[(round / 3) % 3];
        if (round % 2)
            spec.ring =
                Ring{Vec2(any(bug_limits::kCoordinate), -0.0), any(bug_limits::kRingRadius)};
        for (int t = 0; t < round % 4; ++t)
            spec.trees.push_back(
                Tree{Vec2(any(bug_limits::kCoordinate), 1e-300), any(bug_limits::kTreeRadius)});
        for (int i = 0; i < round % 5; ++i) {
            BugSpec bug;
            bug.behavior = kBehaviors[(round + i) % 5];
            bug.mass = std::max(1.0, any(bug_limits::kMass));
            bug.position = Vec2(any(bug_limits::kCoordinate), rng.uniform(-1, 1) * 1e-7);
            bug.heading = any(bug_limits::kHeading);
            if (i % 3 == 1) bug.target = Vec2(0.1 + 0.2, -1.0 / 3.0);
            if (i % 3 == 2) bug.waypoints = {Vec2(1e5 / 7, 2), Vec2(-0.0, 5e-324)};
            if (i % 2 == 1) bug.steering = SteeringMode::Spring;
            if (i % 3 == 0 && round % 3 == 0)
                bug.path = BugPath{{PathKeyPose{Vec2(any(bug_limits::kCoordinate), 1e-300),
                                                any(bug_limits::kHeading)},
                                    PathKeyPose{Vec2(-0.0, any(bug_limits::kCoordinate)), -0.0}},
                                   round % 2 == 0,
                                   any(bug_limits::kPathSpeed)};
            spec.bugs.push_back(bug);
        }
        for (std::size_t i = 0; i < spec.bugs.size(); ++i)
            if (round % 4 == 1 && spec.bugs[i].behavior == Behavior::Controlled &&
                !spec.bugs[i].path)
                spec.recording =
                    BugRecording{i, {std::nullopt, Vec2(any(bug_limits::kCoordinate), 1e-310)}};
        spec.seed = static_cast<std::uint64_t>(any({0, static_cast<double>(bug_limits::kMaxSeed)}));
        spec.dt = any(bug_limits::kDt);
        ASSERT_FALSE(validate(spec).has_value()) << validate(spec)->toString();
        preset.bugs = spec;
        const std::string text = serializePreset(preset);
        const PresetLoadResult r = parse(text);
        ASSERT_TRUE(r.ok()) << r.error->toString() << "\n" << text;
        // Serialising again gives the same text: every double came back with the same bits
        // (the shortest form that reads back exactly), -0.0 and denormals included.
        EXPECT_EQ(serializePreset(*r.preset), text);
        EXPECT_EQ(*r.preset->bugs, spec);
        for (std::size_t i = 0; i < spec.bugs.size(); ++i)
            EXPECT_EQ(std::bit_cast<std::uint64_t>(r.preset->bugs->bugs[i].position.y),
                      std::bit_cast<std::uint64_t>(spec.bugs[i].position.y));
    }
}

TEST(PresetBugs, SaveRefusesABugWorldThatWouldNotLoad) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("motionlab-bugs-" + std::to_string(::getpid()) + ".json");
    Preset preset;
    preset.bugs = BugWorldSpec{};
    BugSpec bug;
    bug.mass = 0.0;
    preset.bugs->bugs = {bug};
    const std::optional<PresetDiagnostic> error = savePreset(file, preset);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->path, "bugs.bugs[0].mass");
    EXPECT_TRUE(contains(error->message, "not saved, because the preset would not load"));
    EXPECT_FALSE(std::filesystem::exists(file));
    // Neither section: nothing to save.
    const std::optional<PresetDiagnostic> empty = savePreset(file, Preset{});
    ASSERT_TRUE(empty.has_value());
    EXPECT_EQ(empty->path, "motion");
    preset.bugs->bugs[0].mass = 1.0;
    EXPECT_FALSE(savePreset(file, preset).has_value());
    const PresetLoadResult back = loadPreset(file);
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back.preset->bugs, *preset.bugs);
    std::filesystem::remove(file);
}
