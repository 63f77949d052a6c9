// The meshes of a preset's object and obstacles (preset/scene_meshes.h): built, placed, OBJ files
// resolved against the preset's folder and read once, and every failure named by field and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "geometry/shape.h"
#include "preset/scene_meshes.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace fs = std::filesystem;

namespace {

Preset twoPoses() {
    Preset preset;
    preset.name = "meshes";
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 0.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0)}};
    return preset;
}

ObstacleSpec obstacle(const ShapeSpec& shape, const Vec3& position = Vec3(0.0),
                      const Quat& rotation = Quat(1.0, 0.0, 0.0, 0.0)) {
    ObstacleSpec o;
    o.shape = shape;
    o.position = position;
    o.rotation = rotation;
    return o;
}

// A folder with meshes/tri.obj (one triangle), meshes/bad.obj (a vertex short of a number on
// line 3) and meshes/sliver.obj (a triangle and a zero-area one).
fs::path meshFolder() {
    const fs::path folder = fs::path(::testing::TempDir()) / "motionlab-scene-meshes";
    fs::create_directories(folder / "meshes");
    std::ofstream(folder / "meshes" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(folder / "meshes" / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n";
    std::ofstream(folder / "meshes" / "sliver.obj")
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n";
    return folder;
}

}  // namespace

TEST(SceneMeshes, WithoutAnObjectTheDartMovesAndThereAreNoObstacles) {
    const SceneMeshesResult r = buildSceneMeshes(twoPoses(), "", "p.json");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.meshes->object.triangles, makeDart().triangles);
    EXPECT_EQ(r.meshes->object.positions, makeDart().positions);
    EXPECT_TRUE(r.meshes->obstacles.empty());
    EXPECT_TRUE(r.meshes->poses.empty());
    EXPECT_EQ(r.objFilesRead, 0);
}

TEST(SceneMeshes, BuildsTheObjectAndEachObstacleWithItsPose) {
    Preset preset = twoPoses();
    preset.object = ShapeSpec::box(Vec3(1.0, 2.0, 3.0));
    const Quat turn(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);
    preset.scene = SceneSpec{};
    preset.scene->obstacles = {obstacle(ShapeSpec::sphere(0.5, 1), Vec3(1.0, 2.0, 3.0), turn),
                               obstacle(ShapeSpec::meshFile("meshes/tri.obj", 2.0))};
    const SceneMeshesResult r = buildSceneMeshes(preset, meshFolder(), "p.json");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.meshes->object.positions, makeBox(Vec3(1.0, 2.0, 3.0)).positions);
    ASSERT_EQ(r.meshes->obstacles.size(), 2u);
    ASSERT_EQ(r.meshes->poses.size(), 2u);
    EXPECT_EQ(r.meshes->obstacles[0].triangles.size(), 80u);
    EXPECT_EQ(r.meshes->poses[0], Pose::fromPositionRotation(Vec3(1.0, 2.0, 3.0), turn));
    EXPECT_EQ(r.meshes->obstacles[1].positions[2], Vec3(0.0, 2.0, 0.0));
    EXPECT_EQ(r.meshes->poses[1], Pose::identity());
    EXPECT_TRUE(r.warnings.empty());
}

TEST(SceneMeshes, AnObjNamedByManyObstaclesIsReadOnce) {
    Preset preset = twoPoses();
    preset.object = ShapeSpec::meshFile("meshes/tri.obj");
    preset.scene = SceneSpec{};
    for (int i = 0; i < 5; ++i)
        preset.scene->obstacles.push_back(
            obstacle(ShapeSpec::meshFile(i % 2 ? "meshes/../meshes/tri.obj" : "meshes/tri.obj"),
                     Vec3(i, 0.0, 0.0)));
    preset.scene->obstacles.push_back(obstacle(ShapeSpec::meshFile("meshes/tri.obj", 3.0)));
    const SceneMeshesResult r = buildSceneMeshes(preset, meshFolder(), "p.json");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.objFilesRead, 2);  // the file at scale 1 and at scale 3
    ASSERT_EQ(r.meshes->obstacles.size(), 6u);
    EXPECT_EQ(r.meshes->obstacles[4].positions, r.meshes->object.positions);
    EXPECT_EQ(r.meshes->obstacles[5].positions[1], Vec3(3.0, 0.0, 0.0));
    EXPECT_EQ(r.meshes->poses[3].O, Vec3(3.0, 0.0, 0.0));
}

TEST(SceneMeshes, AMalformedObjIsAnErrorAtTheFieldNamingTheFileAndLine) {
    Preset preset = twoPoses();
    preset.scene = SceneSpec{};
    preset.scene->obstacles = {obstacle(ShapeSpec::sphere(1.0)),
                               obstacle(ShapeSpec::meshFile("meshes/bad.obj"))};
    const fs::path folder = meshFolder();
    const SceneMeshesResult r = buildSceneMeshes(preset, folder, "p.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->file, "p.json");
    EXPECT_EQ(r.error->path, "scene.obstacles[1].mesh");
    EXPECT_EQ(r.error->message.rfind((folder / "meshes/bad.obj").string() +
                                         ":3: a vertex needs three numbers x y z, found 2",
                                     0),
              0u)
        << r.error->message;
}

TEST(SceneMeshes, AMissingObjIsAnErrorAtTheObjectsField) {
    Preset preset = twoPoses();
    preset.object = ShapeSpec::meshFile("nowhere.obj");
    const SceneMeshesResult r = buildSceneMeshes(preset, meshFolder(), "p.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->path, "motion.object.mesh");
    EXPECT_TRUE(contains(r.error->message, "nowhere.obj: no such file")) << r.error->message;
    EXPECT_EQ(r.error->toString().rfind("p.json: motion.object.mesh: ", 0), 0u);
}

TEST(SceneMeshes, AnInvalidShapeIsAnErrorAtItsField) {
    Preset preset = twoPoses();
    preset.scene = SceneSpec{};
    preset.scene->obstacles = {obstacle(ShapeSpec::box(Vec3(1.0, 0.0, 1.0)))};
    const SceneMeshesResult r = buildSceneMeshes(preset, "", "p.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->path, "scene.obstacles[0].size[1]");
}

TEST(SceneMeshes, DroppedTrianglesWarnOncePerFile) {
    Preset preset = twoPoses();
    preset.scene = SceneSpec{};
    preset.scene->obstacles = {obstacle(ShapeSpec::meshFile("meshes/sliver.obj")),
                               obstacle(ShapeSpec::meshFile("meshes/sliver.obj"))};
    const SceneMeshesResult r = buildSceneMeshes(preset, meshFolder(), "p.json");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "scene.obstacles[0].mesh");
    EXPECT_TRUE(contains(r.warnings[0].message, "dropped 1 degenerate triangle (zero area) of 2"))
        << r.warnings[0].message;
    EXPECT_EQ(r.meshes->obstacles[1].triangles.size(), 1u);
}
