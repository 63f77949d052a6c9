// The glTF of a motion: parsed back with tinygltf, its baked channels checked against the motion
// evaluated independently at the same times, its accessors against their data.
#include <gtest/gtest.h>

#include "export/export.h"
#include "export_support.h"
#include "motion/motion.h"
#include "motion/timing.h"

namespace motionlab::test {
namespace {

struct Exported {
    ExportResult result;
    tinygltf::Model model;
};

Exported exportMotion(const Preset& preset, ExportFormat format, const ExportSettings& settings) {
    const SceneMeshes meshes = meshesOf(preset);
    Exported out;
    out.result = buildExport(preset, &meshes, format, settings, "test.json");
    EXPECT_TRUE(out.result.ok()) << out.result.error;
    if (out.result.ok()) out.model = parseGltf(out.result.bytes, format == ExportFormat::Glb);
    return out;
}

// The sample times the export promises, computed here on their own: k / fps while below the
// end, then the end.
std::vector<double> expectedTimes(double end, double fps) {
    std::vector<double> times;
    for (long long k = 0; static_cast<double>(k) / fps < end - 1e-12; ++k)
        times.push_back(static_cast<double>(k) / fps);
    times.push_back(end);
    return times;
}

// Checks that the object's translation and rotation channels, at every key of the sampler,
// equal the motion evaluated at u = timing.parameter(t_k), to 1e-6 (relative to the size).
void expectBakedMotion(const Preset& preset, const tinygltf::Model& model, double fps,
                       double duration) {
    Motion motion;
    motion.update(preset.motion);
    TimingMap timing;
    timing.assign(preset.motion, duration);
    const std::vector<double> times = expectedTimes(timing.endTime(), fps);

    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Animation& animation = model.animations[0];
    EXPECT_EQ(animation.name, "motion");
    const int object = nodeNamed(model, "object");
    ASSERT_GE(object, 0);
    const tinygltf::AnimationSampler* translation = samplerOf(animation, object, "translation");
    const tinygltf::AnimationSampler* rotation = samplerOf(animation, object, "rotation");
    ASSERT_NE(translation, nullptr);
    ASSERT_NE(rotation, nullptr);
    EXPECT_EQ(translation->interpolation, "LINEAR");
    EXPECT_EQ(rotation->interpolation, "LINEAR");
    EXPECT_EQ(translation->input, rotation->input);
    const std::vector<double> input = readAccessor(model, translation->input);
    const std::vector<double> positions = readAccessor(model, translation->output);
    const std::vector<double> rotations = readAccessor(model, rotation->output);
    ASSERT_EQ(input.size(), times.size());
    ASSERT_EQ(positions.size(), 3 * times.size());
    ASSERT_EQ(rotations.size(), 4 * times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        EXPECT_EQ(input[k], static_cast<float>(times[k])) << k;
        const Pose pose = motion.evaluate(timing.parameter(times[k]));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(positions[3 * k + static_cast<std::size_t>(c)], pose.O[c],
                        1e-6 * std::max(1.0, std::abs(pose.O[c])))
                << "sample " << k << " axis " << c;
        const std::vector<double> q(rotations.begin() + static_cast<long>(4 * k),
                                    rotations.begin() + static_cast<long>(4 * k + 4));
        EXPECT_LT(rotationGap(q, pose.rotation()), 1e-6) << "sample " << k;
    }
}

TEST(MotionGltf, ParsesBackWithTheObjectKeyPosesAndOneAnimation) {
    const Preset preset = loadShipped("default.json");
    for (ExportFormat format : {ExportFormat::Gltf, ExportFormat::Glb}) {
        const Exported out = exportMotion(preset, format, {});
        const tinygltf::Model& model = out.model;
        EXPECT_EQ(model.asset.version, "2.0");
        EXPECT_EQ(model.asset.generator, "motionlab");
        ASSERT_EQ(model.scenes.size(), 1u);
        EXPECT_EQ(model.defaultScene, 0);
        // The object and the five key poses, all roots.
        ASSERT_EQ(model.nodes.size(), 6u);
        EXPECT_EQ(out.result.nodes, 6u);
        EXPECT_EQ(model.scenes[0].nodes.size(), 6u);
        EXPECT_EQ(model.nodes[0].name, "object");
        for (int j = 0; j < 5; ++j)
            EXPECT_GE(nodeNamed(model, "keypose " + std::to_string(j)), 0);
        ASSERT_EQ(model.buffers.size(), 1u);
        if (format == ExportFormat::Gltf) {
            EXPECT_EQ(model.buffers[0].uri.rfind("data:application/octet-stream;base64,", 0), 0u);
        } else {
            EXPECT_TRUE(model.buffers[0].uri.empty());
        }
        EXPECT_EQ(out.result.frames, 241);  // 4 s at 60 per second, both ends
    }
}

TEST(MotionGltf, BakedTransformsEqualTheMotionAtEverySampleTime) {
    for (const char* name : {"default.json", "flying-loop.json", "compare-decoupled.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        for (double fps : {60.0, 7.0}) {
            ExportSettings settings;
            settings.fps = fps;
            settings.duration = 2.5;
            expectBakedMotion(preset, exportMotion(preset, ExportFormat::Glb, settings).model, fps,
                              2.5);
        }
    }
}

TEST(MotionGltf, TimedKeyPosesAreHitAtTheirOwnTimes) {
    Preset preset = loadShipped("default.json");
    const double times[] = {0.0, 0.5, 1.25, 2.0, 3.5};
    for (std::size_t j = 0; j < preset.motion.keyPoses.size(); ++j)
        preset.motion.keyPoses[j].time = times[j];
    ExportSettings settings;
    settings.fps = 4.0;  // every key time is a multiple of 1/4
    settings.duration = 9.0;
    const Exported out = exportMotion(preset, ExportFormat::Gltf, settings);
    ASSERT_EQ(out.result.warnings.size(), 1u);
    EXPECT_NE(out.result.warnings[0].find("duration"), std::string::npos);
    expectBakedMotion(preset, out.model, 4.0, 9.0);

    const tinygltf::Animation& animation = out.model.animations.at(0);
    const int object = nodeNamed(out.model, "object");
    const auto* translation = samplerOf(animation, object, "translation");
    const auto* rotation = samplerOf(animation, object, "rotation");
    const std::vector<double> input = readAccessor(out.model, translation->input);
    EXPECT_EQ(input.back(), 3.5f);
    for (std::size_t j = 0; j < preset.motion.keyPoses.size(); ++j) {
        const KeyPose& key = preset.motion.keyPoses[j];
        ASSERT_NE(std::find(input.begin(), input.end(), static_cast<float>(times[j])), input.end());
        const std::vector<double> p =
            interpolate(input, readAccessor(out.model, translation->output), 3, times[j]);
        const std::vector<double> q =
            interpolate(input, readAccessor(out.model, rotation->output), 4, times[j]);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(p[static_cast<std::size_t>(c)], key.position[c], 1e-6);
        EXPECT_LT(rotationGap(q, key.rotation), 1e-6) << "key pose " << j;
        // The key pose's static node sits there too.
        const tinygltf::Node& node = out.model.nodes.at(
            static_cast<std::size_t>(nodeNamed(out.model, "keypose " + std::to_string(j))));
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(
                node.translation.empty() ? 0.0 : node.translation[static_cast<std::size_t>(c)],
                key.position[c], 1e-12);
        const std::vector<double> r =
            node.rotation.empty() ? std::vector<double>{0, 0, 0, 1} : node.rotation;
        EXPECT_LT(rotationGap(r, key.rotation), 1e-12);
    }
}

TEST(MotionGltf, TheLastSampleIsAtTheEndWhenTheRateDoesNotDivideIt) {
    const Preset preset = loadShipped("default.json");
    ExportSettings settings;
    settings.fps = 3.0;
    settings.duration = 1.9;  // samples 0, 1/3, ..., 5/3, then 1.9
    const Exported out = exportMotion(preset, ExportFormat::Glb, settings);
    EXPECT_EQ(out.result.frames, 7);
    expectBakedMotion(preset, out.model, 3.0, 1.9);
}

TEST(MotionGltf, ALongMotionKeepsItsFloatTimesStrictlyIncreasing) {
    const Preset preset = loadShipped("flying-loop.json");
    ExportSettings settings;
    settings.fps = 10.0;
    settings.duration = 1000.00001;  // the end and the sample at 1000 s are one float
    const Exported out = exportMotion(preset, ExportFormat::Glb, settings);
    EXPECT_EQ(out.result.frames, 10001);
    expectConsistentAccessors(out.model);
    const tinygltf::Accessor& input = out.model.accessors.at(
        static_cast<std::size_t>(out.model.animations.at(0).samplers.at(0).input));
    EXPECT_EQ(input.maxValues, std::vector<double>{static_cast<float>(1000.00001)});
}

TEST(MotionGltf, AccessorsFitTheirViewsAndCarryTheirDataBounds) {
    for (const char* name : {"default.json", "contact-box.json", "flying-bunny.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        for (ExportFormat format : {ExportFormat::Gltf, ExportFormat::Glb}) {
            expectConsistentAccessors(exportMotion(preset, format, {}).model);
        }
    }
}

TEST(MotionGltf, AMeshOfMoreThan65535VerticesHasUnsignedIntIndices) {
    Preset preset = loadShipped("default.json");
    ShapeSpec sphere;
    sphere.kind = ShapeKind::Sphere;
    sphere.radius = 0.5;
    sphere.subdivision = 7;  // 163,842 vertices
    preset.object = sphere;
    ExportSettings settings;
    settings.keyPoses = false;
    const Exported out = exportMotion(preset, ExportFormat::Glb, settings);
    expectConsistentAccessors(out.model);
    const tinygltf::Primitive& primitive = out.model.meshes.at(0).primitives.at(0);
    const tinygltf::Accessor& positions =
        out.model.accessors.at(static_cast<std::size_t>(primitive.attributes.at("POSITION")));
    const tinygltf::Accessor& indices =
        out.model.accessors.at(static_cast<std::size_t>(primitive.indices));
    EXPECT_EQ(positions.count, 163842u);
    EXPECT_EQ(indices.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    EXPECT_EQ(indices.count, 3u * 327680u);
    // The small meshes keep 16-bit indices.
    const tinygltf::Model dart =
        exportMotion(loadShipped("default.json"), ExportFormat::Glb, {}).model;
    EXPECT_EQ(
        dart.accessors.at(static_cast<std::size_t>(dart.meshes.at(0).primitives.at(0).indices))
            .componentType,
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
}

TEST(MotionGltf, ObstaclesAreStaticMeshNodesAtTheirPoses) {
    for (const char* name : {"contact-box.json", "flying-bunny.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        const SceneMeshes meshes = meshesOf(preset);
        ASSERT_FALSE(meshes.obstacles.empty());
        const tinygltf::Model model = exportMotion(preset, ExportFormat::Glb, {}).model;
        for (std::size_t i = 0; i < meshes.obstacles.size(); ++i) {
            const int index = nodeNamed(model, "obstacle " + std::to_string(i));
            ASSERT_GE(index, 0);
            const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
            const Pose& pose = meshes.poses[i];
            const std::vector<double> t =
                node.translation.empty() ? std::vector<double>{0, 0, 0} : node.translation;
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(t[static_cast<std::size_t>(c)], pose.O[c]);
            const std::vector<double> r =
                node.rotation.empty() ? std::vector<double>{0, 0, 0, 1} : node.rotation;
            EXPECT_LT(rotationGap(r, pose.rotation()), 1e-15);
            ASSERT_GE(node.mesh, 0);
            const tinygltf::Primitive& primitive =
                model.meshes[static_cast<std::size_t>(node.mesh)].primitives.at(0);
            const std::vector<double> p = readAccessor(model, primitive.attributes.at("POSITION"));
            ASSERT_EQ(p.size(), 3 * meshes.obstacles[i].positions.size());
            for (std::size_t v = 0; v < meshes.obstacles[i].positions.size(); ++v)
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(p[3 * v + static_cast<std::size_t>(c)],
                              static_cast<float>(meshes.obstacles[i].positions[v][c]));
            for (const tinygltf::AnimationChannel& channel : model.animations.at(0).channels)
                EXPECT_NE(channel.target_node, index);
        }
        // Without obstacles and key poses: the object alone.
        ExportSettings settings;
        settings.obstacles = false;
        settings.keyPoses = false;
        EXPECT_EQ(exportMotion(preset, ExportFormat::Glb, settings).model.nodes.size(), 1u);
    }
}

}  // namespace
}  // namespace motionlab::test
