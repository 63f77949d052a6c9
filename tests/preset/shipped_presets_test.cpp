// The presets shipped in presets/: every one loads without errors or warnings and is written as
// motionlab writes it; each motion preset shows what it is meant to, and each bug preset, stepped,
// plays out as described.
// [SECTION] Motion presets
// [SECTION] Objects and obstacles
// [SECTION] Bug presets
// [SECTION] Twister presets
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bugs/make_world.h"
#include "bugs/step.h"
#include "geometry/shape.h"
#include "geometry/twister.h"
#include "math/quaternion.h"
#include "motion/motion.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "support/bugs_support.h"
#include "support/preset_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace fs = std::filesystem;

// [SECTION] Motion presets

namespace {

Preset loadShipped(const std::string& name) {
    const PresetLoadResult r = loadPreset(kPresetFolder / name);
    if (!r.ok()) ADD_FAILURE() << r.error->toString();
    return r.preset.value_or(Preset{});
}

// The rotation angles between consecutive key poses (and from the last to the first of a
// closed loop).
std::vector<double> turnAngles(const MotionSpec& motion) {
    std::vector<double> angles;
    const std::size_t n = motion.keyPoses.size();
    for (std::size_t i = 0; i < (motion.closed ? n : n - 1); ++i) {
        const Quat& a = motion.keyPoses[i].rotation;
        const Quat& b = motion.keyPoses[(i + 1) % n].rotation;
        angles.push_back(rotationAngle(b * glm::conjugate(a)));
    }
    return angles;
}

// The unit axis of the rotation that takes a to b (b a^-1), for a rotation of more than 1e-6.
Vec3 relativeAxis(const Quat& a, const Quat& b) {
    const Quat r = b * glm::conjugate(a);
    return glm::normalize(Vec3(r.x, r.y, r.z));
}

}  // namespace

TEST(ShippedPresets, AllLoadWithoutErrorsOrWarnings) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        names.push_back(e.path().filename().string());
        const PresetLoadResult r = loadPreset(e.path());
        ASSERT_TRUE(r.ok()) << r.error->toString();
        for (const PresetDiagnostic& w : r.warnings)
            ADD_FAILURE() << w.toString();
        for (const KeyPose& k : r.preset->motion.keyPoses)
            EXPECT_TRUE(isUnit(k.rotation, 1e-12)) << e.path();
        // Shipped files are written as motionlab writes them: an editor save changes no text.
        EXPECT_EQ(serializePreset(*r.preset), readText(e.path())) << e.path();
    }
    std::sort(names.begin(), names.end());
    const std::vector<std::string> required = {
        "compare-decoupled.json", "contact-box.json", "default.json",     "flying-bunny.json",
        "flying-loop.json",       "flying-path.json", "screwbender.json", "two-poses.json"};
    EXPECT_TRUE(std::includes(names.begin(), names.end(), required.begin(), required.end()));
}

TEST(ShippedPresets, DefaultIsAnOpenScrewMotionOfFourOrFivePoses) {
    const Preset p = loadShipped("default.json");
    EXPECT_GE(p.motion.keyPoses.size(), 4u);
    EXPECT_LE(p.motion.keyPoses.size(), 5u);
    EXPECT_FALSE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
}

TEST(ShippedPresets, TwoPosesTurnALongWayAboutATiltedAxisWhileMoving) {
    const Preset p = loadShipped("two-poses.json");
    ASSERT_EQ(p.motion.keyPoses.size(), 2u);
    const KeyPose& s = p.motion.keyPoses[0];
    const KeyPose& e = p.motion.keyPoses[1];
    EXPECT_GT(rotationAngle(e.rotation * glm::conjugate(s.rotation)), kPi / 2);
    const Vec3 axis = relativeAxis(s.rotation, e.rotation);
    for (int c = 0; c < 3; ++c)
        EXPECT_LT(std::abs(axis[c]), 0.95) << "axis along a world axis";
    EXPECT_GT(glm::length(e.position - s.position), 1.0);
}

TEST(ShippedPresets, FlyingPathTurnsAboutDifferentAxes) {
    const Preset p = loadShipped("flying-path.json");
    ASSERT_GE(p.motion.keyPoses.size(), 6u);
    // Collect the axes of the rotations between consecutive poses that differ by more than
    // 20 degrees from every axis seen so far (in either direction).
    std::vector<Vec3> distinct;
    for (std::size_t i = 0; i + 1 < p.motion.keyPoses.size(); ++i) {
        const Vec3 axis =
            relativeAxis(p.motion.keyPoses[i].rotation, p.motion.keyPoses[i + 1].rotation);
        const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](const Vec3& d) {
            return std::abs(glm::dot(d, axis)) > std::cos(20.0 * kPi / 180.0);
        });
        if (!seen) distinct.push_back(axis);
    }
    EXPECT_GE(distinct.size(), 4u);
}

TEST(ShippedPresets, FlyingLoopIsAClosedBSplineCircuitWithModerateTurns) {
    const Preset p = loadShipped("flying-loop.json");
    EXPECT_TRUE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(p.motion.subdivision.scheme, Scheme::BSpline);
    EXPECT_EQ(p.motion.subdivision.levels, 4);
    ASSERT_GE(p.motion.keyPoses.size(), 6u);
    // Every neighbour turns, and none nearly half a turn (where smoothing breaks down).
    for (const double angle : turnAngles(p.motion)) {
        EXPECT_GT(angle, 0.3);
        EXPECT_LT(angle, 1.5);
    }
}

TEST(ShippedPresets, ScrewBenderTurnsEveryControlPoseAndUsesJarek) {
    const Preset p = loadShipped("screwbender.json");
    EXPECT_FALSE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(p.motion.subdivision.scheme, Scheme::Jarek);
    EXPECT_EQ(p.motion.subdivision.levels, 4);
    ASSERT_GE(p.motion.keyPoses.size(), 5u);
    for (const double angle : turnAngles(p.motion)) {
        EXPECT_GT(angle, 0.9);
        EXPECT_LT(angle, 1.5);
    }
}

TEST(ShippedPresets, CompareDecoupledHasTheScrewBenderPosesWithLerpAndSlerp) {
    const Preset screws = loadShipped("screwbender.json");
    const Preset decoupled = loadShipped("compare-decoupled.json");
    EXPECT_EQ(decoupled.motion.interpolation, Interpolation::Decoupled);
    EXPECT_EQ(decoupled.motion.subdivision.scheme, Scheme::FourPoint);
    EXPECT_EQ(decoupled.motion.subdivision.levels, screws.motion.subdivision.levels);
    EXPECT_EQ(decoupled.motion.closed, screws.motion.closed);
    // The same control poses, bit for bit: only the averaging differs.
    ASSERT_EQ(decoupled.motion.keyPoses.size(), screws.motion.keyPoses.size());
    for (std::size_t i = 0; i < screws.motion.keyPoses.size(); ++i) {
        EXPECT_EQ(decoupled.motion.keyPoses[i].position, screws.motion.keyPoses[i].position);
        EXPECT_EQ(decoupled.motion.keyPoses[i].rotation, screws.motion.keyPoses[i].rotation);
    }
}

TEST(ShippedPresets, SmoothedPresetsKeepEveryFourPointStencilWellUnderAHalfTurn) {
    // The edge rule averages V_h and V_k, three segments apart (with the phantom poses beyond
    // the ends of an open motion); near a half-turn that average could take the other way
    // round (docs/subdivision.md, Limits).
    int smoothed = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        const Preset p = loadShipped(e.path().filename().string());
        const MotionSpec& m = p.motion;
        if (m.subdivision.scheme == Scheme::Polyscrew) continue;
        ++smoothed;
        std::vector<Quat> q;
        for (const KeyPose& k : m.keyPoses)
            q.push_back(k.rotation);
        const std::size_t n = q.size();
        std::vector<std::pair<Quat, Quat>> stencils;
        if (m.closed) {
            for (std::size_t i = 0; i < n; ++i)
                stencils.emplace_back(q[(i + n - 1) % n], q[(i + 2) % n]);
        } else {
            // The rotations of the phantoms S(V_0, -1, V_1) and S(V_{n-1}, -1, V_{n-2}).
            std::vector<Quat> extended = {q[0] * glm::conjugate(q[1]) * q[0]};
            extended.insert(extended.end(), q.begin(), q.end());
            extended.push_back(q[n - 1] * glm::conjugate(q[n - 2]) * q[n - 1]);
            for (std::size_t i = 0; i + 1 < n; ++i)
                stencils.emplace_back(extended[i], extended[i + 3]);
        }
        for (const auto& [h, k] : stencils)
            EXPECT_LT(rotationAngle(k * glm::conjugate(h)), 2.6) << e.path();
    }
    EXPECT_EQ(smoothed, 4);
}

// [SECTION] Objects and obstacles

namespace {

// The distance from p to the obstacle (negative inside): exact for a box; for a sphere, to the
// true sphere, which is at most the distance to its icosphere (that lies inside it).
double obstacleDistance(const Vec3& p, const ObstacleSpec& o) {
    const Vec3 local = o.pose().inverseTransformPoint(p);
    if (o.shape.kind == ShapeKind::Sphere) return glm::length(local) - o.shape.radius;
    EXPECT_EQ(o.shape.kind, ShapeKind::Box);
    const Vec3 excess = glm::abs(local) - 0.5 * o.shape.size;
    const double outside = glm::length(glm::max(excess, Vec3(0.0)));
    return outside > 0.0 ? outside : std::max({excess.x, excess.y, excess.z});
}

}  // namespace

TEST(ShippedPresets, FlyingBunnyFliesTheBunnyAtLeastAFifthClearOfEveryObstacle) {
    const Preset p = loadShipped("flying-bunny.json");
    ASSERT_TRUE(p.object.has_value());
    EXPECT_EQ(*p.object, ShapeSpec::meshFile("meshes/bunny.obj"));
    EXPECT_NE(p.motion.subdivision.scheme, Scheme::Polyscrew);
    ASSERT_TRUE(p.scene.has_value());
    ASSERT_GE(p.scene->obstacles.size(), 3u);
    const SceneMeshesResult built = buildSceneMeshes(p, kPresetFolder, "flying-bunny.json");
    ASSERT_TRUE(built.ok()) << built.error->toString();
    EXPECT_TRUE(built.warnings.empty());
    const TriMesh& bunny = built.meshes->object;
    EXPECT_GE(bunny.triangles.size(), 300u);
    EXPECT_LE(bunny.triangles.size(), 2000u);
    // Every point of a triangle is within its longest edge of one of its corners.
    double longest = 0.0;
    for (const auto& e : bunny.edges)
        longest = std::max(longest, glm::length(bunny.positions[e[0]] - bunny.positions[e[1]]));
    Motion motion;
    motion.update(p.motion);
    const int samples = 2000;
    double nearest = 1e300, step = 0.0;
    std::vector<Vec3> previous, placed(bunny.positions.size());
    for (int i = 0; i <= samples; ++i) {
        const Pose pose = motion.evaluate(static_cast<double>(i) / samples);
        for (std::size_t v = 0; v < placed.size(); ++v)
            placed[v] = pose.transformPoint(bunny.positions[v]);
        for (const ObstacleSpec& o : p.scene->obstacles)
            for (const Vec3& q : placed)
                nearest = std::min(nearest, obstacleDistance(q, o));
        for (std::size_t v = 0; v < previous.size(); ++v)
            step = std::max(step, glm::length(placed[v] - previous[v]));
        previous = placed;
    }
    // Between two samples a vertex moves at most about step (the motion is smooth).
    EXPECT_GE(nearest - longest - step, 0.2)
        << "nearest " << nearest << ", longest edge " << longest << ", step " << step;
    EXPECT_LT(nearest, 1.5);  // it does fly close to them
}

TEST(ShippedPresets, ContactBoxScrewsATiltedBoxCornerFirstIntoAWallInTheMiddleThird) {
    const Preset p = loadShipped("contact-box.json");
    ASSERT_TRUE(p.object.has_value());
    EXPECT_EQ(*p.object, ShapeSpec::box(Vec3(1.0)));
    ASSERT_TRUE(p.scene.has_value());
    ASSERT_EQ(p.scene->obstacles.size(), 1u);
    const ObstacleSpec& wall = p.scene->obstacles[0];
    EXPECT_EQ(wall.shape, ShapeSpec::box(Vec3(6.0, 6.0, 0.5)));
    const TriMesh box = makeBox(Vec3(1.0));
    Motion motion;
    motion.update(p.motion);
    // A turn about Z with a slide along it: every corner keeps its height above the centre, so
    // the leading corner (m ahead) meets the wall's back face z = -0.25 when the centre, moving
    // from -4 to 2, is at -0.25 - m.
    const Pose start = motion.evaluate(0.0);
    double m = -1e300;
    for (const Vec3& v : box.positions)
        m = std::max(m, start.transformVector(v).z);
    const double u = (3.75 - m) / 6.0;
    EXPECT_GT(u, 1.0 / 3.0);
    EXPECT_LT(u, 2.0 / 3.0);
    // The least distance of a box corner to the wall at u.
    const auto gap = [&](double at, int* corners = nullptr) {
        const Pose pose = motion.evaluate(at);
        double d = 1e300;
        for (const Vec3& v : box.positions) {
            const double dv = obstacleDistance(pose.transformPoint(v), wall);
            if (corners && dv < 1e-3) ++*corners;
            d = std::min(d, dv);
        }
        return d;
    };
    int touching = 0;
    EXPECT_NEAR(gap(u, &touching), 0.0, 1e-12);
    EXPECT_EQ(touching, 1);  // one corner alone
    EXPECT_GT(gap(u - 1e-6), 0.0);
    EXPECT_LT(gap(u + 1e-6), 0.0);
    for (int i = 0; i <= 1000; ++i) {
        if (i / 1000.0 < u - 1e-9) {
            EXPECT_GT(gap(i / 1000.0), 0.0) << i;
        }
    }
}

// [SECTION] Bug presets

namespace {

BugWorldSpec shipped(const std::string& name) {
    const PresetLoadResult r = loadPreset(kPresetFolder / name);
    EXPECT_TRUE(r.ok()) << name << ": " << (r.error ? r.error->toString() : "");
    EXPECT_TRUE(r.warnings.empty()) << name;
    if (!r.ok() || !r.preset->bugs) {
        ADD_FAILURE() << name << " has no bugs section";
        return BugWorldSpec{};
    }
    EXPECT_FALSE(r.preset->hasMotion()) << name;
    return *r.preset->bugs;
}

BugWorld stepped(const BugWorldSpec& spec, int steps) {
    BugWorld world = makeWorld(spec);
    for (int i = 0; i < steps; ++i)
        EXPECT_FALSE(stepWorld(world, spec.params()).has_value());
    return world;
}

std::size_t countOf(const BugWorldSpec& spec, Behavior behavior) {
    return static_cast<std::size_t>(
        std::count_if(spec.bugs.begin(), spec.bugs.end(),
                      [&](const BugSpec& b) { return b.behavior == behavior; }));
}

}  // namespace

TEST(ShippedBugPresets, SumoRingPitsYourBugAgainstAHeavierSumoBugThatPushesItOut) {
    const BugWorldSpec spec = shipped("sumo-ring.json");
    ASSERT_TRUE(spec.ring.has_value());
    ASSERT_EQ(spec.bugs.size(), 2u);
    EXPECT_EQ(spec.bugs[0].behavior, Behavior::Controlled);
    EXPECT_EQ(spec.bugs[1].behavior, Behavior::Sumo);
    EXPECT_GT(spec.bugs[1].mass, spec.bugs[0].mass);
    const BugWorld world = stepped(spec, 300);
    EXPECT_EQ(world.match.winner, MatchWinner::Sumo);
    EXPECT_GE(world.outStep[0], 0);
}

TEST(ShippedBugPresets, SumoBrawlHasSeveralSumoBugsThatPushOneAnotherOut) {
    const BugWorldSpec spec = shipped("sumo-brawl.json");
    ASSERT_TRUE(spec.ring.has_value());
    EXPECT_GE(countOf(spec, Behavior::Sumo), 3u);
    EXPECT_EQ(countOf(spec, Behavior::Controlled), 1u);
    const BugWorld world = stepped(spec, 500);
    int sumoOut = 0;
    for (std::size_t i = 0; i < world.bugCount(); ++i)
        sumoOut += world.bodies[i].behavior == Behavior::Sumo && world.outStep[i] >= 0;
    EXPECT_GE(sumoOut, 1);
}

TEST(ShippedBugPresets, AggressiveBugsReachTheHeadsOfOtherBugs) {
    const BugWorldSpec spec = shipped("aggressive.json");
    EXPECT_GE(countOf(spec, Behavior::Aggressive), 3u);
    const BugWorld world = stepped(spec, 600);
    for (std::size_t i = 0; i < world.bugCount(); ++i) {
        if (world.bodies[i].behavior != Behavior::Aggressive) continue;
        double nearest = 1e9;
        for (std::size_t j = 0; j < world.bugCount(); ++j)
            if (j != i)
                nearest =
                    std::min(nearest, distance(headOf(world.bodies[i]), headOf(world.bodies[j])));
        EXPECT_LT(nearest, 3.5) << "hunter " << i;
    }
}

TEST(ShippedBugPresets, SubmissiveCongaKeepsItsChainOfFollowers) {
    const BugWorldSpec spec = shipped("submissive-conga.json");
    ASSERT_GE(spec.bugs.size(), 6u);
    EXPECT_EQ(spec.bugs[0].behavior, Behavior::Controlled);
    EXPECT_EQ(countOf(spec, Behavior::Submissive), spec.bugs.size() - 1);
    BugWorld world = makeWorld(spec);
    double longest = 0.0;
    for (int chunk = 0; chunk < 20; ++chunk) {
        for (int i = 0; i < 100; ++i)
            ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
        for (std::size_t k = 1; k < world.bugCount(); ++k) {
            const BugBody& a = world.bodies[k - 1];
            const BugBody& b = world.bodies[k];
            longest = std::max(longest, std::hypot(a.x - b.x, a.y - b.y));
        }
    }
    // Every follower stays about 5 behind the one in front, within the vicinity, for 2000 steps
    // while the leader walks its loop.
    EXPECT_LT(longest, 8.0);
    EXPECT_GT(world.steering[0].waypointIndex + world.step / 1000, 1u);
}

TEST(ShippedBugPresets, ForestBugsWalkTheirLoopsAmongTheTrees) {
    const BugWorldSpec spec = shipped("forest.json");
    EXPECT_GE(spec.trees.size(), 8u);
    EXPECT_GE(countOf(spec, Behavior::Controlled), 3u);
    BugWorld world = makeWorld(spec);
    std::vector<int> moves(world.bugCount(), 0);
    std::vector<std::uint32_t> last(world.bugCount());
    for (std::size_t i = 0; i < world.bugCount(); ++i)
        last[i] = world.steering[i].waypointIndex;
    double closestBark = 1e9;
    for (int step = 0; step < 1500; ++step) {
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
        for (std::size_t i = 0; i < world.bugCount(); ++i) {
            if (world.steering[i].waypointIndex != last[i]) ++moves[i];
            last[i] = world.steering[i].waypointIndex;
            for (const Tree& t : world.trees)
                closestBark = std::min(
                    closestBark,
                    distance(Vec2(world.bodies[i].x, world.bodies[i].y), t.position) - t.radius);
        }
    }
    for (std::size_t i = 0; i < world.bugCount(); ++i)
        if (spec.bugs[i].behavior == Behavior::Controlled) {
            EXPECT_GE(moves[i], 3) << "walker " << i;
        }
    EXPECT_GT(closestBark, 1.0);  // the trees keep the bodies off their bark
}

// [SECTION] Twister presets

namespace {

// The volume a closed, outward mesh encloses (the divergence theorem over its triangles).
double enclosedVolume(const std::vector<Vec3>& positions, const TriMesh& mesh) {
    double volume = 0.0;
    for (const auto& t : mesh.triangles)
        volume += glm::dot(positions[t[0]], glm::cross(positions[t[1]], positions[t[2]]));
    return volume / 6.0;
}

struct WarpedPreset {
    Preset preset;
    TriMesh mesh;              // unwarped
    std::vector<Vec3> warped;  // its positions, warped
    std::vector<TwisterHandle> handles;
};

WarpedPreset warpShipped(const std::string& name) {
    WarpedPreset w;
    w.preset = loadShipped(name);
    if (!w.preset.twister) {
        ADD_FAILURE() << name << " has no twister";
        return w;
    }
    const SceneMeshesResult built = buildSceneMeshes(w.preset, kPresetFolder, name);
    if (!built.ok()) {
        ADD_FAILURE() << built.error->toString();
        return w;
    }
    EXPECT_TRUE(built.warnings.empty());
    w.mesh = built.meshes->twister;
    w.handles = twisterHandles(*w.preset.twister);
    TwisterWarp warp;
    EXPECT_FALSE(warp.assign(w.handles).has_value());
    w.warped.resize(w.mesh.positions.size());
    warp.apply(w.mesh.positions, w.warped);
    return w;
}

// The index of the vertex nearest p.
std::size_t nearestVertex(const std::vector<Vec3>& positions, const Vec3& p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < positions.size(); ++i)
        if (glm::length(positions[i] - p) < glm::length(positions[best] - p)) best = i;
    return best;
}

}  // namespace

TEST(ShippedTwisterPresets, TwisterBarBendsTheBarItsEndsMovedAndTurnedToTheHandles) {
    const WarpedPreset w = warpShipped("twister-bar.json");
    ASSERT_EQ(w.handles.size(), 2u);
    EXPECT_EQ(w.preset.twister->mesh, ShapeSpec::meshFile("meshes/bar.obj"));
    ASSERT_GE(w.mesh.positions.size(), 1000u);  // enough vertices along it to bend
    for (const TwisterHandle& handle : w.handles) {
        // The centre of each end face is a vertex and the grab point: it lands on the handle.
        const std::size_t end = nearestVertex(w.mesh.positions, handle.grab.O);
        ASSERT_EQ(w.mesh.positions[end], handle.grab.O);
        EXPECT_LT(glm::length(w.warped[end] - handle.current.O), 1e-12);
        // The end face turns with the handle: a corner of the face 0.28 from its centre keeps its
        // place relative to the centre, turned by the handle's rotation, to second order.
        const Vec3 corner = handle.grab.O + Vec3(0.0, 0.2, 0.2);
        const std::size_t c = nearestVertex(w.mesh.positions, corner);
        ASSERT_EQ(w.mesh.positions[c], corner);
        const Vec3 turned = handle.current.transformVector(Vec3(0.0, 0.2, 0.2));
        EXPECT_LT(glm::length((w.warped[c] - w.warped[end]) - turned), 0.02);
    }
    // A bow: both ends rise 0.512 above the middle's old height, the middle sinks; the ends are
    // above the middle by more than the arc's own sagitta.
    const std::size_t middle = nearestVertex(w.mesh.positions, Vec3(0.0, -0.2, 0.0));
    ASSERT_EQ(w.mesh.positions[middle], Vec3(0.0, -0.2, 0.0));
    EXPECT_LT(w.warped[middle].y, -0.2);
    EXPECT_GT(w.handles[0].current.O.y - w.warped[middle].y, 0.5 + 0.2);
    EXPECT_NEAR(w.warped[middle].x, 0.0, 1e-12);  // the setup is mirror-symmetric
    // Bending roughly keeps the volume (0.64): within 5 %.
    const double before = enclosedVolume(w.mesh.positions, w.mesh);
    EXPECT_NEAR(before, 4.0 * 0.4 * 0.4, 1e-9);
    EXPECT_NEAR(enclosedVolume(w.warped, w.mesh) / before, 1.0, 0.05);
}

TEST(ShippedTwisterPresets, TwisterSporkPullsATwistedLobeOutOfTheSphereAndHoldsItsLowerHalf) {
    const WarpedPreset w = warpShipped("twister-spork.json");
    ASSERT_EQ(w.handles.size(), 2u);
    const TwisterHandle& pull = w.handles[0];
    const TwisterHandle& hold = w.handles[1];
    EXPECT_EQ(hold.current, hold.grab);
    EXPECT_GT(glm::length(pull.current.O - pull.grab.O), 1.0);
    // The pole is a vertex and the pulling handle's grab point: it lands on the handle.
    const std::size_t pole = nearestVertex(w.mesh.positions, pull.grab.O);
    ASSERT_LT(glm::length(w.mesh.positions[pole] - pull.grab.O), 1e-12);
    EXPECT_LT(glm::length(w.warped[pole] - pull.current.O), 1e-12);
    // Its neighbours (0.04 away) turn with the handle (a quarter turn about the pulling
    // direction).
    int neighbours = 0;
    for (std::size_t i = 0; i < w.mesh.positions.size(); ++i) {
        const Vec3 offset = w.mesh.positions[i] - w.mesh.positions[pole];
        const double distance = glm::length(offset);
        if (distance == 0.0 || distance > 0.05) continue;
        ++neighbours;
        const Vec3 turned = pull.current.transformVector(pull.grab.inverseTransformVector(offset));
        // To first order: the error is of the order of distance^2.
        EXPECT_LT(glm::length((w.warped[i] - w.warped[pole]) - turned), 4.0 * distance * distance);
        // A quarter turn about Y: seen from above, the offset is perpendicular to where it was.
        EXPECT_LT(std::abs(turned.x * offset.x + turned.z * offset.z), 1e-12);
    }
    EXPECT_GE(neighbours, 5);
    // Every vertex farther than the pulling handle's radius from its grab point stays, bit for
    // bit: the lower half and more.
    std::size_t still = 0;
    for (std::size_t i = 0; i < w.mesh.positions.size(); ++i) {
        if (glm::length(w.mesh.positions[i] - pull.grab.O) < pull.radius) continue;
        EXPECT_EQ(w.warped[i], w.mesh.positions[i]);
        ++still;
    }
    EXPECT_GT(still, w.mesh.positions.size() / 2);
    // The lobe adds volume: the sphere's 4.19 grows by more than a quarter.
    const double before = enclosedVolume(w.mesh.positions, w.mesh);
    EXPECT_GT(enclosedVolume(w.warped, w.mesh), 1.25 * before);
}
