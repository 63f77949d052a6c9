// The moving object ("motion.object") and the "scene" section (preset/scene_section.cpp): every
// shape read and written back exactly, absent sections changing no byte, and every error and
// warning at its JSON path.
// [SECTION] Round trip
// [SECTION] Bad input
// [SECTION] validate(Preset)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

constexpr const char* kTwoPoses = R"("keyposes": [
        {"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
        {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])";

// A valid two-pose preset with the given motion.object text (none when empty) and scene text
// (none when empty).
std::string withObjectAndScene(const std::string& object, const std::string& scene) {
    std::string text = R"({"format": "motionlab-preset", "version": 1, "name": "t", "motion": {)";
    text += kTwoPoses;
    if (!object.empty()) text += ", \"object\": " + object;
    text += "}";
    if (!scene.empty()) text += ", \"scene\": " + scene;
    text += "}";
    return text;
}

std::string withObject(const std::string& object) {
    return withObjectAndScene(object, "");
}

std::string withObstacle(const std::string& obstacle) {
    return withObjectAndScene("", R"({"obstacles": [)" + obstacle + "]}");
}

Preset twoPoses() {
    Preset preset;
    preset.name = "scene";
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 2.0, 3.0), Quat(0.0, 0.0, 1.0, 0.0)}};
    return preset;
}

// One obstacle of each shape, every optional field set on some and not on others, awkward
// doubles among the values.
SceneSpec everyShape() {
    SceneSpec scene;
    ObstacleSpec box;
    box.shape = ShapeSpec::box(Vec3(0.1, 1.0 / 3.0, 7.0));
    box.position = Vec3(-0.0, 2.5, 1e5);
    box.rotation = Quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
    scene.obstacles.push_back(box);
    ObstacleSpec sphere;
    sphere.shape = ShapeSpec::sphere(0.3, 0);
    scene.obstacles.push_back(sphere);
    ObstacleSpec plain;
    plain.shape = ShapeSpec::sphere(2.0);
    plain.position = Vec3(1.0, -1.0, 0.1);
    scene.obstacles.push_back(plain);
    ObstacleSpec mesh;
    mesh.shape = ShapeSpec::meshFile("meshes/bunny.obj", 0.75);
    scene.obstacles.push_back(mesh);
    ObstacleSpec unscaled;
    unscaled.shape = ShapeSpec::meshFile("rock.obj");
    scene.obstacles.push_back(unscaled);
    ObstacleSpec dart;
    dart.shape = ShapeSpec::dart(2.0);
    scene.obstacles.push_back(dart);
    return scene;
}

}  // namespace

// [SECTION] Round trip

TEST(PresetScene, EveryShapeRoundTripsExactlyAndTheSecondSaveIsTheSameText) {
    for (const ShapeSpec& object :
         {ShapeSpec::dart(), ShapeSpec::dart(0.5), ShapeSpec::box(Vec3(1.0, 2.0, 0.1)),
          ShapeSpec::sphere(0.7), ShapeSpec::sphere(0.7, 5), ShapeSpec::meshFile("a b.obj"),
          ShapeSpec::meshFile("meshes/bunny.obj", 1.0 / 3.0)}) {
        Preset preset = twoPoses();
        preset.object = object;
        preset.scene = everyShape();
        const std::string text = serializePreset(preset);
        const PresetLoadResult r = parse(text);
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_TRUE(r.warnings.empty()) << r.warnings[0].toString();
        ASSERT_TRUE(r.preset->object.has_value());
        EXPECT_EQ(*r.preset->object, object);
        ASSERT_TRUE(r.preset->scene.has_value());
        EXPECT_EQ(*r.preset->scene, *preset.scene);  // == on doubles: every value exact
        EXPECT_TRUE(sameBits(r.preset->scene->obstacles[0].position.x, -0.0));
        EXPECT_EQ(serializePreset(*r.preset), text);
    }
}

TEST(PresetScene, TheObjectIsWrittenLastInTheMotionAndTheSceneAfterTheMotion) {
    Preset preset = twoPoses();
    preset.object = ShapeSpec::sphere(0.5, 2);
    preset.scene = SceneSpec{};
    ObstacleSpec box;
    box.shape = ShapeSpec::box(Vec3(1.0, 2.0, 3.0));
    box.position = Vec3(0.0, 1.0, -2.0);
    preset.scene->obstacles.push_back(box);
    ObstacleSpec mesh;
    mesh.shape = ShapeSpec::meshFile("m.obj", 2.0);
    preset.scene->obstacles.push_back(mesh);
    preset.view = ViewSpec{};
    const std::string text = serializePreset(preset);
    const std::string expected = R"(    "levels": 4,
    "object": {
      "shape": "sphere",
      "radius": 0.5,
      "subdivision": 2
    }
  },
  "scene": {
    "obstacles": [
      {
        "shape": "box",
        "size": [1.0, 2.0, 3.0],
        "position": [0.0, 1.0, -2.0],
        "rotation": [0.0, 0.0, 0.0, 1.0]
      },
      {
        "mesh": "m.obj",
        "scale": 2.0,
        "position": [0.0, 0.0, 0.0],
        "rotation": [0.0, 0.0, 0.0, 1.0]
      }
    ]
  },
  "view": {)";
    EXPECT_TRUE(contains(text, expected)) << text;
}

TEST(PresetScene, WithoutObjectOrSceneNothingIsWrittenAndNothingIsSet) {
    Preset preset = twoPoses();
    const std::string text = serializePreset(preset);
    EXPECT_FALSE(contains(text, "\"object\":")) << text;
    EXPECT_FALSE(contains(text, "\"scene\":")) << text;
    const PresetLoadResult r = parse(text);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r.preset->object.has_value());
    EXPECT_FALSE(r.preset->scene.has_value());
}

TEST(PresetScene, PositionAndRotationDefaultToTheOriginAndTheIdentity) {
    const PresetLoadResult r = parse(withObstacle(R"({"shape": "sphere", "radius": 1})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    const ObstacleSpec& o = r.preset->scene->obstacles.at(0);
    EXPECT_EQ(o.position, Vec3(0.0));
    EXPECT_EQ(o.rotation, Quat(1.0, 0.0, 0.0, 0.0));
    EXPECT_EQ(o.shape, ShapeSpec::sphere(1.0));
    EXPECT_FALSE(o.shape.subdivision.has_value());  // kept absent, so a save writes none
    EXPECT_FALSE(contains(serializePreset(*r.preset), "subdivision"));
}

TEST(PresetScene, AnEmptySceneAndAnEmptyObstacleListReadAsNoObstacles) {
    for (const char* scene : {"{}", R"({"obstacles": []})"}) {
        const PresetLoadResult r = parse(withObjectAndScene("", scene));
        ASSERT_TRUE(r.ok()) << r.error->toString();
        ASSERT_TRUE(r.preset->scene.has_value());
        EXPECT_TRUE(r.preset->scene->obstacles.empty());
        EXPECT_TRUE(contains(serializePreset(*r.preset), "\"obstacles\": []"));
    }
}

TEST(PresetScene, ANonUnitRotationIsNormalisedWithAWarningAsKeyPosesAre) {
    const PresetLoadResult r = parse(withObstacle(
        R"({"shape": "box", "size": [1, 1, 1], "position": [1, 2, 3], "rotation": [0, 0, 0, 2]})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->scene->obstacles[0].rotation, Quat(1.0, 0.0, 0.0, 0.0));
    EXPECT_EQ(r.preset->scene->obstacles[0].position, Vec3(1.0, 2.0, 3.0));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "scene.obstacles[0].rotation");
    EXPECT_TRUE(contains(r.warnings[0].message, "not a unit quaternion (norm 2)"))
        << r.warnings[0].message;
}

TEST(PresetScene, FieldsOfAnotherShapeAndUnknownFieldsWarn) {
    const PresetLoadResult r = parse(
        withObjectAndScene(R"({"shape": "box", "size": [1, 1, 1], "radius": 2, "colour": "red"})",
                           R"({"obstacles": [{"mesh": "m.obj", "subdivision": 3, "size": [1, 2, 3]},
                          {"shape": "dart", "radius": 1}], "lights": 2})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 6u);
    EXPECT_EQ(r.warnings[0].path, "motion.object.radius");
    EXPECT_EQ(r.warnings[0].message, "not a field of a box; ignored");
    EXPECT_EQ(r.warnings[1].path, "motion.object.colour");
    EXPECT_EQ(r.warnings[1].message,
              "unknown field, ignored; the fields known here are shape, mesh, size, radius, "
              "subdivision, scale");
    EXPECT_EQ(r.warnings[2].path, "scene.obstacles[0].size");
    EXPECT_EQ(r.warnings[2].message, "not a field of a mesh; ignored");
    EXPECT_EQ(r.warnings[3].path, "scene.obstacles[0].subdivision");
    EXPECT_EQ(r.warnings[4].path, "scene.obstacles[1].radius");
    EXPECT_EQ(r.warnings[4].message, "not a field of the dart; ignored");
    EXPECT_EQ(r.warnings[5].path, "scene.lights");
    EXPECT_EQ(r.warnings[5].message, "unknown field, ignored; the fields known here are obstacles");
    // Ignored: the box keeps no radius, so a save writes none.
    EXPECT_EQ(*r.preset->object, ShapeSpec::box(Vec3(1.0)));
    EXPECT_EQ(r.preset->scene->obstacles[0].shape, ShapeSpec::meshFile("m.obj"));
}

// [SECTION] Bad input

TEST(PresetScene, EachBadShapeFieldIsAnErrorAtItsPath) {
    expectError(parse(withObject(R"({"shape": "cone"})")), "motion.object.shape",
                {"expected \"dart\", \"box\" or \"sphere\", found \"cone\""});
    expectError(parse(withObject(R"({"size": [1, 1, 1]})")), "motion.object.shape",
                {"missing field"});
    expectError(parse(withObject(R"({"shape": "box", "mesh": "m.obj"})")), "motion.object",
                {"has both \"shape\" and \"mesh\"; expected exactly one"});
    expectError(parse(withObject(R"({"shape": "sphere", "radius": 0})")), "motion.object.radius",
                {"expected a number from 1e-06 to 1e+06, found the number 0"});
    expectError(parse(withObject(R"({"shape": "sphere"})")), "motion.object.radius",
                {"missing field"});
    expectError(parse(withObject(R"({"shape": "sphere", "radius": 1, "subdivision": 8})")),
                "motion.object.subdivision", {"expected an integer from 0 to 7"});
    expectError(parse(withObject(R"({"shape": "sphere", "radius": 1, "subdivision": 1.5})")),
                "motion.object.subdivision", {"expected an integer"});
    expectError(parse(withObject(R"({"shape": "dart", "scale": -1})")), "motion.object.scale",
                {"expected a number from 1e-06 to 1e+06"});
    expectError(parse(withObject(R"({"mesh": ""})")), "motion.object.mesh",
                {"expected the name of an OBJ file"});
    expectError(parse(withObject(R"({"mesh": 3})")), "motion.object.mesh", {"expected a string"});
    expectError(parse(withObject(R"("dart")")), "motion.object", {"expected an object"});
    expectError(parse(withObstacle(R"({"shape": "box", "size": [1, 2]})")),
                "scene.obstacles[0].size", {"[sx, sy, sz]"});
    expectError(parse(withObstacle(R"({"shape": "box", "size": [1, 2, 1e7]})")),
                "scene.obstacles[0].size[2]", {"expected a number from 1e-06 to 1e+06"});
    expectError(parse(withObstacle(R"({"shape": "box", "size": [1, "2", 1]})")),
                "scene.obstacles[0].size[1]", {"expected"});
}

TEST(PresetScene, EachBadObstacleFieldIsAnErrorAtItsPath) {
    const std::string ok = R"({"shape": "sphere", "radius": 1}, )";
    expectError(parse(withObstacle(ok + ok + R"({"shape": "box", "size": [1, 0, 1]})")),
                "scene.obstacles[2].size[1]", {"expected a number from 1e-06"});
    expectError(parse(withObstacle(ok + R"({"shape": "sphere", "radius": 1, "position": [0, 0]})")),
                "scene.obstacles[1].position", {"[x, y, z]"});
    expectError(parse(withObstacle(R"({"shape": "sphere", "radius": 1, "position": [0, 2e6, 0]})")),
                "scene.obstacles[0].position[1]", {"expected a number from -1e+06 to 1e+06"});
    expectError(
        parse(withObstacle(R"({"shape": "sphere", "radius": 1, "rotation": [0, 0, 0, 0]})")),
        "scene.obstacles[0].rotation", {"must not be the zero quaternion"});
    expectError(parse(withObstacle(R"({"shape": "sphere", "radius": 1, "rotation": [0, 0, 1]})")),
                "scene.obstacles[0].rotation", {"[x, y, z, w]"});
    expectError(parse(withObjectAndScene("", R"({"obstacles": {}})")), "scene.obstacles",
                {"expected an array"});
    expectError(parse(withObjectAndScene("", R"([])")), "scene", {"expected an object"});
}

TEST(PresetScene, TooManyObstaclesIsAnError) {
    std::string list;
    for (int i = 0; i <= kMaxObstacles; ++i)
        list += std::string(i ? "," : "") + R"({"shape": "dart"})";
    expectError(parse(withObjectAndScene("", R"({"obstacles": [)" + list + "]}")),
                "scene.obstacles", {"expected at most 10000 obstacles, found 10001"});
}

TEST(PresetScene, ASceneAloneIsNotAPreset) {
    const PresetLoadResult r = parse(
        R"({"format": "motionlab-preset", "version": 1, "name": "t", "scene": {"obstacles": []}})");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->path, "motion");
}

// [SECTION] validate(Preset)

TEST(PresetScene, ValidateNamesTheObjectAndTheObstacleFields) {
    Preset preset = twoPoses();
    EXPECT_FALSE(validate(preset, "p.json").has_value());
    preset.object = ShapeSpec::sphere(std::numeric_limits<double>::quiet_NaN());
    ASSERT_TRUE(validate(preset, "p.json"));
    EXPECT_EQ(validate(preset, "p.json")->path, "motion.object.radius");
    EXPECT_EQ(validate(preset, "p.json")->file, "p.json");
    preset.object = ShapeSpec::dart();
    preset.scene = everyShape();
    EXPECT_FALSE(validate(preset, "p.json").has_value());
    preset.scene->obstacles[3].rotation = Quat(0.5, 0.5, 0.5, 0.0);
    EXPECT_EQ(validate(preset, "p.json")->path, "scene.obstacles[3].rotation");
    preset.scene->obstacles[3].rotation = Quat(1.0, 0.0, 0.0, 0.0);
    preset.scene->obstacles[2].shape.size = Vec3(-1.0);  // a sphere: its size is not checked
    EXPECT_FALSE(validate(preset, "p.json").has_value());
    preset.scene->obstacles[0].shape.size.z = 0.0;
    EXPECT_EQ(validate(preset, "p.json")->path, "scene.obstacles[0].size[2]");
}
