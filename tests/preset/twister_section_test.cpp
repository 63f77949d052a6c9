// The "twister" section (preset/twister_section.cpp): every field read and written back exactly,
// defaults, a twister alone as a document, and every error and warning at its JSON path.
// [SECTION] Round trip
// [SECTION] Bad input
// [SECTION] validate(Preset)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// A document of only a twister section with the given text.
std::string withTwister(const std::string& twister) {
    return R"({"format": "motionlab-preset", "version": 1, "name": "t", "twister": )" + twister +
           "}";
}

// A twister section of a unit sphere and the given handles text.
std::string withHandles(const std::string& handles) {
    return withTwister(R"({"mesh": {"shape": "sphere", "radius": 1}, "handles": [)" + handles +
                       "]}");
}

constexpr const char* kGoodHandle =
    R"({"grab": {"position": [1, 0, 0]}, "pose": {"position": [2, 0, 0]}, "radius": 1})";

// Two handles with awkward doubles, one turned at its grab, both turned at their pose.
TwisterSpec awkwardTwister(const ShapeSpec& mesh) {
    TwisterSpec twister;
    twister.mesh = mesh;
    TwisterHandleSpec a;
    a.grabPosition = Vec3(-0.0, 1.0 / 3.0, 1e5);
    a.grabRotation = Quat(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
    a.position = Vec3(0.1, 0.2, 0.3);
    a.rotation = Quat(0.5, 0.5, 0.5, 0.5);
    a.radius = 2.0 / 3.0;
    TwisterHandleSpec b;
    b.grabPosition = Vec3(1.0, 0.0, 0.0);
    b.position = Vec3(1.0, 5e-324, 0.0);
    b.rotation = Quat(std::cos(0.1), 0.0, 0.0, std::sin(0.1));
    b.radius = 1e6;
    twister.handles = {a, b};
    return twister;
}

}  // namespace

// [SECTION] Round trip

TEST(PresetTwister, EveryFieldRoundTripsExactlyAndTheSecondSaveIsTheSameText) {
    for (const ShapeSpec& mesh :
         {ShapeSpec::sphere(0.7, 5), ShapeSpec::box(Vec3(4.0, 0.25, 0.5)), ShapeSpec::dart(),
          ShapeSpec::meshFile("meshes/bar.obj", 1.0 / 3.0)}) {
        Preset preset;
        preset.name = "twist";
        preset.twister = awkwardTwister(mesh);
        const std::string text = serializePreset(preset);
        const PresetLoadResult r = parse(text);
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_TRUE(r.warnings.empty()) << r.warnings[0].toString();
        ASSERT_TRUE(r.preset->twister.has_value());
        EXPECT_EQ(*r.preset->twister, *preset.twister);  // == on doubles: every value exact
        EXPECT_TRUE(sameBits(r.preset->twister->handles[0].grabPosition.x, -0.0));
        EXPECT_FALSE(r.preset->hasMotion());
        EXPECT_EQ(serializePreset(*r.preset), text);
    }
}

TEST(PresetTwister, IsWrittenAfterTheSceneWithItsFieldsInOrder) {
    Preset preset;
    preset.name = "t";
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)}};
    preset.scene = SceneSpec{};
    preset.twister = awkwardTwister(ShapeSpec::sphere(1.0));
    const std::string text = serializePreset(preset);
    const std::size_t scene = text.find("\"scene\"");
    const std::size_t twister = text.find("\"twister\"");
    ASSERT_NE(twister, std::string::npos);
    EXPECT_LT(scene, twister);
    const std::size_t mesh = text.find("\"mesh\"", twister);
    const std::size_t handles = text.find("\"handles\"", twister);
    const std::size_t grab = text.find("\"grab\"", twister);
    const std::size_t pose = text.find("\"pose\"", twister);
    const std::size_t radius = text.find("\"radius\": 0.6666666666666666", twister);
    EXPECT_LT(mesh, handles);
    EXPECT_LT(handles, grab);
    EXPECT_LT(grab, pose);
    EXPECT_LT(pose, radius);
    EXPECT_NE(radius, std::string::npos);
}

TEST(PresetTwister, WithoutATwisterNothingIsWritten) {
    Preset preset;
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)}};
    EXPECT_FALSE(contains(serializePreset(preset), "twister"));
    const PresetLoadResult r = parse(serializePreset(preset));
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r.preset->twister.has_value());
}

TEST(PresetTwister, ATwisterAloneIsADocument) {
    const PresetLoadResult r = parse(withHandles(kGoodHandle));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_FALSE(r.preset->hasMotion());
    EXPECT_FALSE(r.preset->bugs.has_value());
    ASSERT_TRUE(r.preset->twister.has_value());
    EXPECT_EQ(r.preset->twister->mesh, ShapeSpec::sphere(1.0));
    ASSERT_EQ(r.preset->twister->handles.size(), 1u);
    EXPECT_FALSE(validate(*r.preset, "p.json").has_value());
}

TEST(PresetTwister, RotationsDefaultToTheIdentityAndThePoseToTheGrab) {
    const PresetLoadResult r = parse(withHandles(
        R"({"grab": {"position": [1, 2, 3], "rotation": [0, 0, 1, 0]}, "radius": 1.5})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    const TwisterHandleSpec& h = r.preset->twister->handles[0];
    EXPECT_EQ(h.grabPosition, Vec3(1, 2, 3));
    EXPECT_EQ(h.grabRotation, Quat(0, 0, 0, 1));  // (w, x, y, z) of [x, y, z, w] = [0, 0, 1, 0]
    EXPECT_EQ(h.position, h.grabPosition);
    EXPECT_EQ(h.rotation, h.grabRotation);
    EXPECT_EQ(h.radius, 1.5);

    const PresetLoadResult identity = parse(withHandles(kGoodHandle));
    ASSERT_TRUE(identity.ok());
    EXPECT_EQ(identity.preset->twister->handles[0].grabRotation, Quat(1, 0, 0, 0));
    EXPECT_EQ(identity.preset->twister->handles[0].rotation, Quat(1, 0, 0, 0));
    EXPECT_EQ(identity.preset->twister->handles[0].position, Vec3(2, 0, 0));

    const PresetLoadResult none = parse(withTwister(R"({"mesh": {"shape": "dart"}})"));
    ASSERT_TRUE(none.ok()) << none.error->toString();
    EXPECT_TRUE(none.preset->twister->handles.empty());
}

TEST(PresetTwister, ANonUnitRotationIsNormalisedWithAWarningAsKeyPosesAre) {
    const PresetLoadResult r = parse(withHandles(
        R"({"grab": {"position": [0, 0, 0]}, "pose": {"position": [0, 0, 0], "rotation": [0, 0, 0, 2]}, "radius": 1})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->twister->handles[0].rotation, Quat(1, 0, 0, 0));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "twister.handles[0].pose.rotation");
}

TEST(PresetTwister, UnknownFieldsWarnAtTheirPaths) {
    const PresetLoadResult r = parse(withTwister(
        R"({"mesh": {"shape": "sphere", "radius": 1, "size": [1, 1, 1]}, "extra": 1, "handles": [
            {"grab": {"position": [0, 0, 0], "spin": 0}, "radius": 1, "colour": "red"}]})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    std::vector<std::string> paths;
    for (const PresetDiagnostic& w : r.warnings)
        paths.push_back(w.path);
    EXPECT_EQ(paths, (std::vector<std::string>{"twister.mesh.size", "twister.handles[0].grab.spin",
                                               "twister.handles[0].colour", "twister.extra"}));
}

// [SECTION] Bad input

TEST(PresetTwister, EachBadFieldIsAnErrorAtItsPath) {
    const std::string ok = std::string(kGoodHandle) + ", ";
    expectError(parse(withTwister("[]")), "twister", {"expected an object"});
    expectError(parse(withTwister(R"({"handles": []})")), "twister.mesh", {"missing field"});
    expectError(parse(withTwister(R"({"mesh": {"shape": "sphere", "radius": 0}})")),
                "twister.mesh.radius", {"expected a number from 1e-06"});
    expectError(parse(withTwister(R"({"mesh": {"shape": "cube"}})")), "twister.mesh.shape",
                {"expected \"dart\", \"box\" or \"sphere\""});
    expectError(
        parse(withTwister(R"({"mesh": {"shape": "box", "size": [1, 1, 1]}, "handles": {}})")),
        "twister.handles", {"expected an array"});
    expectError(parse(withHandles(ok + R"({"grab": {"position": [0, 0, 0]}, "radius": 0})")),
                "twister.handles[1].radius",
                {"expected a number from 1e-06 to 1e+06, found the number 0"});
    expectError(parse(withHandles(ok + R"({"grab": {"position": [0, 0, 0]}})")),
                "twister.handles[1].radius", {"missing field"});
    expectError(parse(withHandles(R"({"pose": {"position": [0, 0, 0]}, "radius": 1})")),
                "twister.handles[0].grab", {"missing field"});
    expectError(parse(withHandles(R"({"grab": {"rotation": [0, 0, 0, 1]}, "radius": 1})")),
                "twister.handles[0].grab.position", {"missing field"});
    expectError(parse(withHandles(R"({"grab": {"position": [0, 0]}, "radius": 1})")),
                "twister.handles[0].grab.position", {"[x, y, z]"});
    expectError(parse(withHandles(R"({"grab": {"position": [0, 2e6, 0]}, "radius": 1})")),
                "twister.handles[0].grab.position[1]", {"expected a number from -1e+06 to 1e+06"});
    expectError(parse(withHandles(
                    R"({"grab": {"position": [0, 0, 0], "rotation": [0, 0, 0, 0]}, "radius": 1})")),
                "twister.handles[0].grab.rotation", {"must not be the zero quaternion"});
    expectError(
        parse(withHandles(
            ok +
            R"({"grab": {"position": [0, 0, 0]}, "pose": {"position": [0, 0, 0], "rotation": [1, 0, 0]}, "radius": 1})")),
        "twister.handles[1].pose.rotation", {"[x, y, z, w]"});
    expectError(parse(withHandles(R"({"grab": {"position": [0, 0, 0]}, "pose": [], "radius": 1})")),
                "twister.handles[0].pose", {"expected an object"});
}

TEST(PresetTwister, MoreThanEightHandlesIsAnError) {
    std::string list;
    for (int i = 0; i <= kMaxTwisterHandles; ++i)
        list += std::string(i ? ", " : "") + kGoodHandle;
    expectError(parse(withHandles(list)), "twister.handles",
                {"expected at most 8 handles, found 9"});
}

TEST(PresetTwister, NoSectionOfContentIsAnErrorThatNamesTheTwister) {
    expectError(parse(R"({"format": "motionlab-preset", "version": 1, "name": "t"})"), "motion",
                {"a \"twister\" section"});
}

// [SECTION] validate(Preset)

TEST(PresetTwister, ValidateNamesTheTwistersFields) {
    Preset preset;
    EXPECT_EQ(validate(preset, "p.json")->path, "motion");
    EXPECT_TRUE(contains(validate(preset, "p.json")->message, "\"twister\""));
    preset.twister = awkwardTwister(ShapeSpec::sphere(1.0));
    EXPECT_FALSE(validate(preset, "p.json").has_value());
    preset.twister->handles[1].radius = -1.0;
    EXPECT_EQ(validate(preset, "p.json")->path, "twister.handles[1].radius");
    EXPECT_EQ(validate(preset, "p.json")->file, "p.json");
    preset.twister->handles[1].radius = 1.0;
    preset.twister->handles[0].grabRotation = Quat(0.0, 0.0, 0.0, 0.0);
    EXPECT_EQ(validate(preset, "p.json")->path, "twister.handles[0].grab.rotation");
    preset.twister->handles[0].grabRotation = Quat(1.0, 0.0, 0.0, 0.0);
    preset.twister->mesh.size = Vec3(0.0);  // a sphere: its size is not checked
    EXPECT_FALSE(validate(preset, "p.json").has_value());
    preset.twister->mesh = ShapeSpec::box(Vec3(1.0, std::numeric_limits<double>::quiet_NaN(), 1.0));
    EXPECT_EQ(validate(preset, "p.json")->path, "twister.mesh.size[1]");
}

TEST(PresetTwister, ItsMeshIsBuiltWithTheSceneAndAMissingObjNamesTheField) {
    Preset preset;
    preset.twister = awkwardTwister(ShapeSpec::sphere(1.0, 2));
    const SceneMeshesResult built = buildSceneMeshes(preset, kPresetFolder, "p.json");
    ASSERT_TRUE(built.ok()) << built.error->toString();
    EXPECT_EQ(built.meshes->twister.positions.size(), 162u);  // 10 4^2 + 2
    EXPECT_EQ(built.meshes->twister.triangles.size(), 320u);

    preset.twister->mesh = ShapeSpec::meshFile("meshes/no-such-file.obj");
    const SceneMeshesResult missing = buildSceneMeshes(preset, kPresetFolder, "p.json");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error->file, "p.json");
    EXPECT_EQ(missing.error->path, "twister.mesh.mesh");
    EXPECT_TRUE(contains(missing.error->message, "no-such-file.obj")) << missing.error->message;

    Preset none;
    none.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)}};
    const SceneMeshesResult without = buildSceneMeshes(none, kPresetFolder, "p.json");
    ASSERT_TRUE(without.ok());
    EXPECT_TRUE(without.meshes->twister.positions.empty());
}
