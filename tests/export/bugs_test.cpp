// The glTF of a bug world: a node per bug, head and foot, animated by a simulation run here on
// its own (makeWorld, makeDrive, applyDrive, stepWorld, as motionlab-cli simulate).
#include <gtest/gtest.h>

#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "drive/drive.h"
#include "export/export.h"
#include "export_support.h"

namespace motionlab::test {
namespace {

// Every state of the world from step 0 to steps, simulated independently of the export.
std::vector<BugWorld> simulateAll(const BugWorldSpec& spec, long long steps) {
    std::vector<BugWorld> states;
    BugWorld world = makeWorld(spec);
    const BugParams params = spec.params();
    const Drive drive = makeDrive(spec);
    states.push_back(world);
    for (long long s = 0; s < steps; ++s) {
        applyDrive(drive, world, params.dt);
        EXPECT_FALSE(stepWorld(world, params).has_value());
        states.push_back(world);
    }
    return states;
}

// The steps the export records: every `every` steps and the last, computed here on their own.
std::vector<long long> keySteps(long long steps, long long every) {
    std::vector<long long> keys;
    for (long long s = 0; s <= steps; ++s)
        if (s % every == 0 || s == steps) keys.push_back(s);
    return keys;
}

std::vector<double> slice(const std::vector<double>& values, std::size_t k, std::size_t n) {
    return {values.begin() + static_cast<long>(k * n),
            values.begin() + static_cast<long>((k + 1) * n)};
}

void expectWalk(const Preset& preset, ExportFormat format, double fps, long long steps,
                long long every) {
    const BugWorldSpec& spec = *preset.bugs;
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.fps = fps;
    settings.steps = steps;
    const ExportResult result = buildExport(preset, nullptr, format, settings, "test.json");
    ASSERT_TRUE(result.ok()) << result.error;
    const tinygltf::Model model = parseGltf(result.bytes, format == ExportFormat::Glb);
    expectConsistentAccessors(model);

    const std::size_t bugs = spec.bugs.size();
    const auto legs = static_cast<std::size_t>(spec.gait.legs);
    const std::size_t floor = spec.trees.size() + (spec.ring ? 1 : 0);
    EXPECT_EQ(model.nodes.size(), bugs * (2 + legs) + floor);
    EXPECT_EQ(result.nodes, model.nodes.size());
    // Roots: bodies, feet and the floor; the heads are the bodies' children.
    EXPECT_EQ(model.scenes.at(0).nodes.size(), bugs * (1 + legs) + floor);

    const std::vector<long long> keys = keySteps(steps, every);
    EXPECT_EQ(result.frames, static_cast<long long>(keys.size()));
    const std::vector<BugWorld> states = simulateAll(spec, steps);
    ASSERT_EQ(model.animations.size(), 1u);
    const tinygltf::Animation& walk = model.animations[0];
    EXPECT_EQ(walk.name, "walk");
    EXPECT_EQ(walk.channels.size(), bugs * (2 + legs));
    for (std::size_t i = 0; i < bugs; ++i) {
        const std::string name = "bug " + std::to_string(i);
        const int body = nodeNamed(model, name);
        const int head = nodeNamed(model, name + " head");
        ASSERT_GE(body, 0);
        ASSERT_GE(head, 0);
        EXPECT_EQ(model.nodes[static_cast<std::size_t>(body)].children, std::vector<int>{head});
        EXPECT_EQ(model.nodes[static_cast<std::size_t>(head)].translation,
                  (std::vector<double>{1.0, 0.0, 0.0}));
        const auto* translation = samplerOf(walk, body, "translation");
        const auto* rotation = samplerOf(walk, body, "rotation");
        ASSERT_NE(translation, nullptr);
        ASSERT_NE(rotation, nullptr);
        const std::vector<double> input = readAccessor(model, translation->input);
        const std::vector<double> t = readAccessor(model, translation->output);
        const std::vector<double> r = readAccessor(model, rotation->output);
        ASSERT_EQ(input.size(), keys.size());
        std::vector<std::vector<double>> feet(legs);
        for (std::size_t f = 0; f < legs; ++f) {
            const int foot = nodeNamed(model, name + " foot " + std::to_string(f));
            ASSERT_GE(foot, 0);
            const auto* sampler = samplerOf(walk, foot, "translation");
            ASSERT_NE(sampler, nullptr);
            feet[f] = readAccessor(model, sampler->output);
            ASSERT_EQ(feet[f].size(), 3 * keys.size());
        }
        for (std::size_t k = 0; k < keys.size(); ++k) {
            const BugWorld& world = states[static_cast<std::size_t>(keys[k])];
            const BugBody& b = world.bodies[i];
            EXPECT_EQ(input[k], static_cast<float>(static_cast<double>(keys[k]) / 60.0));
            // Bug (x, y, z) -> glTF (x, z, -y); the centre at height 0.5.
            EXPECT_EQ(slice(t, k, 3), (std::vector<double>{static_cast<float>(b.x), 0.5f,
                                                           static_cast<float>(-b.y)}))
                << name << " key " << k;
            const Quat heading = glm::angleAxis(b.heading, Vec3(0.0, 1.0, 0.0));
            EXPECT_LT(rotationGap(slice(r, k, 4), heading), 1e-6) << name << " key " << k;
            // The head's world position: c + (cos a, sin a) in the bug world.
            const Vec3 headPoint = Vec3(b.x, 0.5, -b.y) + heading * Vec3(1.0, 0.0, 0.0);
            EXPECT_NEAR(headPoint.x, b.x + std::cos(b.heading), 1e-12);
            EXPECT_NEAR(headPoint.z, -(b.y + std::sin(b.heading)), 1e-12);
            for (std::size_t f = 0; f < legs; ++f) {
                const Foot& foot = world.feet[i * legs + f];
                const std::vector<double> got = slice(feet[f], k, 3);
                const float expected[] = {static_cast<float>(foot.x), static_cast<float>(foot.z),
                                          static_cast<float>(-foot.y)};
                for (std::size_t c = 0; c < 3; ++c)
                    EXPECT_EQ(got[c], expected[c]) << name << " foot " << f << " key " << k;
            }
        }
    }
}

TEST(BugsGltf, EveryBugHeadAndFootFollowsTheSimulation) {
    for (const char* name : {"forest.json", "sumo-ring.json", "path-walk.json"}) {
        SCOPED_TRACE(name);
        const Preset preset = loadShipped(name);
        ASSERT_TRUE(preset.bugs.has_value());
        expectWalk(preset, ExportFormat::Glb, 60.0, 45, 1);
        expectWalk(preset, ExportFormat::Gltf, 20.0, 100, 3);  // keys 0, 3, ..., 99, then 100
    }
}

TEST(BugsGltf, TreesAndTheRingAreStaticNodesOnTheFloor) {
    Preset preset = loadShipped("forest.json");
    preset.bugs->ring = Ring{Vec2(2.0, -3.0), 12.0};
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.steps = 3;
    const ExportResult result =
        buildExport(preset, nullptr, ExportFormat::Glb, settings, "test.json");
    ASSERT_TRUE(result.ok()) << result.error;
    const tinygltf::Model model = parseGltf(result.bytes, true);
    ASSERT_FALSE(preset.bugs->trees.empty());
    for (std::size_t i = 0; i < preset.bugs->trees.size(); ++i) {
        const Tree& tree = preset.bugs->trees[i];
        const int index = nodeNamed(model, "tree " + std::to_string(i));
        ASSERT_GE(index, 0);
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
        EXPECT_EQ(translationOf(node), (Vec3{tree.position.x, 0.0, -tree.position.y}));
        const double r = std::max(tree.radius, 0.2);
        EXPECT_EQ(node.scale, (std::vector<double>{r, 2.5, r}));
    }
    const int ring = nodeNamed(model, "ring");
    ASSERT_GE(ring, 0);
    EXPECT_EQ(translationOf(model.nodes[static_cast<std::size_t>(ring)]), Vec3(2.0, 0.01, 3.0));
    // The band's outer edge is the ring's radius.
    const auto& primitive =
        model.meshes.at(static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(ring)].mesh))
            .primitives.at(0);
    const tinygltf::Accessor& p =
        model.accessors.at(static_cast<std::size_t>(primitive.attributes.at("POSITION")));
    EXPECT_NEAR(p.maxValues.at(0), 12.0, 1e-6);
}

TEST(BugsGltf, ARandomWorldOfManyBugsExportsEveryBug) {
    Preset preset = loadShipped("forest.json");
    preset.bugs = randomWorldSpec(*preset.bugs, 200, 7);
    expectWalk(preset, ExportFormat::Glb, 30.0, 21, 2);
}

TEST(BugsGltf, TheDurationSetsTheStepsAndZeroStepsIsOneKey) {
    const Preset preset = loadShipped("forest.json");
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.duration = 0.5;  // 30 steps at 60 per second
    settings.fps = 10.0;      // a key every 6 steps
    ExportResult result = buildExport(preset, nullptr, ExportFormat::Glb, settings, "test.json");
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(result.frames, 6);
    tinygltf::Model model = parseGltf(result.bytes, true);
    const auto& sampler = model.animations.at(0).samplers.at(0);
    EXPECT_EQ(model.accessors.at(static_cast<std::size_t>(sampler.input)).maxValues,
              std::vector<double>{0.5});

    settings.duration.reset();
    settings.steps = 0;
    result = buildExport(preset, nullptr, ExportFormat::Gltf, settings, "test.json");
    ASSERT_TRUE(result.ok()) << result.error;
    EXPECT_EQ(result.frames, 1);
    model = parseGltf(result.bytes, false);
    expectConsistentAccessors(model);
}

}  // namespace
}  // namespace motionlab::test
