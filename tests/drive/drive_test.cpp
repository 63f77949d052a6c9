// The drive (drive/drive.h): paths walked by arc length along their polytwists, checked against
// Polytwist::evaluate (an independent computation: dense sampling and nearest points), open
// paths that stop and closed ones that wrap, recordings replayed step by step, and an
// applyDrive that allocates nothing.
// [SECTION] Reference: the polytwist sampled densely
// [SECTION] Paths
// [SECTION] Applying the drive
// [SECTION] Allocation
// [SECTION] The shipped preset
#include "drive/drive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "bugs/make_world.h"
#include "bugs/step.h"
#include "preset/preset.h"
#include "support/alloc_counter.h"
#include "support/bugs_support.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// [SECTION] Reference: the polytwist sampled densely

// The path of a polytwist's origin, Polytwist::evaluate(u).O, sampled at u = i / n with n a
// multiple of the segments (so that the kinks at the key poses are samples, not cut), with the
// length of the polyline through the samples up to each: the reference for points and arc
// lengths. Its chords fall short of the arcs by about h^2 / (24 r^2) of their length.
struct SampledPath {
    const Polytwist* polytwist = nullptr;
    std::vector<Vec2> points;
    std::vector<double> length;  // polyline length from u = 0 to sample i

    SampledPath(const Polytwist& p, int perSegment) : polytwist(&p) {
        const int n = p.segmentCount() * perSegment;
        for (int i = 0; i <= n; ++i) {
            points.push_back(p.evaluate(static_cast<double>(i) / n).O);
            length.push_back(i == 0 ? 0.0 : length.back() + distance(points[i - 1], points[i]));
        }
    }
    double total() const { return length.back(); }

    // The u in [0, 1] of the point of the path nearest q: the nearest sample, then a golden
    // section search of |evaluate(u) - q| between its neighbours.
    double nearestU(Vec2 q) const {
        std::size_t best = 0;
        double bestDistance2 = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double dx = points[i].x - q.x, dy = points[i].y - q.y;
            if (dx * dx + dy * dy < bestDistance2) {
                bestDistance2 = dx * dx + dy * dy;
                best = i;
            }
        }
        const double n = static_cast<double>(points.size() - 1);
        double lo = std::max(0.0, (best - 1.0) / n), hi = std::min(1.0, (best + 1.0) / n);
        const auto gap = [&](double u) { return distance(polytwist->evaluate(u).O, q); };
        const double g = (std::sqrt(5.0) - 1.0) / 2.0;
        for (int it = 0; it < 120; ++it) {
            const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
            if (gap(a) < gap(b)) {
                hi = b;
            } else {
                lo = a;
            }
        }
        return 0.5 * (lo + hi);
    }
    // The polyline's length from u = 0 to the point at u.
    double lengthAt(double u) const {
        const double n = static_cast<double>(points.size() - 1);
        const auto i = static_cast<std::size_t>(std::min(std::floor(u * n), n - 1));
        return length[i] + distance(points[i], polytwist->evaluate(u).O);
    }
};

PathKeyPose key(double x, double y, double heading) {
    return PathKeyPose{Vec2(x, y), heading};
}

// A closed loop that does not cross itself: turns of every size, a pure translation (the same
// heading twice), a turn of nearly a half-turn and one of a tenth of a microradian.
BugPath loopPath() {
    return BugPath{{key(0, 0, 0.0), key(8, 0, 0.0), key(12, 3, 1.2), key(11, 9, 1.2 + 1e-7),
                    key(4, 10, 3.0), key(-3, 6, 3.0 + 1.5), key(-2, 1, -0.6)},
                   true,
                   0.3};
}

BugWorldSpec worldWithPath(const BugPath& path, Behavior behavior = Behavior::Controlled) {
    BugSpec walker = bugAt(behavior, 0, 0);
    walker.path = path;
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 40, 40), walker};
    return spec;
}

}  // namespace

// [SECTION] Paths

TEST(DrivePath, MakeDriveJoinsTheKeyPosesByAPolytwist) {
    const BugWorldSpec spec = worldWithPath(loopPath());
    const Drive drive = makeDrive(spec);
    ASSERT_EQ(drive.paths.size(), 1u);
    const DrivenPath& path = drive.paths[0];
    EXPECT_EQ(path.bug, 1u);
    EXPECT_TRUE(path.closed());
    EXPECT_EQ(path.speed, 0.3);
    EXPECT_EQ(path.polytwist.segmentCount(), 7);  // closed: back to the first
    ASSERT_EQ(path.polytwist.keyPoses().size(), 7u);
    EXPECT_EQ(path.polytwist.keyPoses()[2].O, Vec2(12, 3));
    EXPECT_EQ(path.polytwist.keyPoses()[2].heading, 1.2);
    EXPECT_EQ(path.arcLength.size(), 8u);
    EXPECT_EQ(path.arcLength[0], 0.0);
    EXPECT_FALSE(drive.recording.has_value());
    // The polyline through dense samples of the polytwist is as long, to its chords' shortfall.
    const SampledPath reference(path.polytwist, 30'000);
    EXPECT_NEAR(path.length(), reference.total(), 1e-6);
    for (int k = 0; k <= 7; ++k)
        EXPECT_NEAR(path.arcLength[static_cast<std::size_t>(k)], reference.lengthAt(k / 7.0), 1e-6)
            << k;
}

TEST(DrivePath, ArcLengthsAreExactForArcsAndLines) {
    BugPath path{{key(5, 0, kPi / 2), key(0, 5, kPi), key(0, 5, kPi + 1.0), key(3, 9, kPi + 1.0)},
                 false,
                 1.0};
    const Drive drive = makeDrive(worldWithPath(path));
    const std::vector<double>& s = drive.paths[0].arcLength;
    // A quarter turn about the world's origin: a quarter of the circle of radius 5.
    EXPECT_NEAR(s[1], 5.0 * kPi / 2, 1e-14);
    // A turn about the origin of the frame itself: the origin does not move.
    EXPECT_EQ(s[2], s[1]);
    // A pure translation by (3, 4).
    EXPECT_NEAR(s[3] - s[2], 5.0, 1e-14);
    // The quarter circle's midpoint, on the arc; the turn in place is skipped.
    const Vec2 mid = pathPoint(drive.paths[0], 5.0 * kPi / 4);
    EXPECT_NEAR(mid.x, 5.0 * std::sqrt(0.5), 1e-14);
    EXPECT_NEAR(mid.y, 5.0 * std::sqrt(0.5), 1e-14);
    const Vec2 along = pathPoint(drive.paths[0], s[2] + 2.5);
    EXPECT_NEAR(along.x, 1.5, 1e-14);
    EXPECT_NEAR(along.y, 7.0, 1e-14);
}

TEST(DrivePath, TargetsLieOnThePolytwistSpeedTimesDtApartAlongIt) {
    BugWorldSpec spec = worldWithPath(loopPath());
    spec.dt = 0.5;
    const Drive drive = makeDrive(spec);
    const DrivenPath& path = drive.paths[0];
    const SampledPath reference(path.polytwist, 30'000);
    const double stride = path.speed * spec.dt;
    const int steps = static_cast<int>(path.length() / stride) + 40;  // once round, and on
    BugWorld world = worldOf(spec);
    double previous = 0.0;
    for (int k = 0; k <= steps; k += 3) {
        world.step = k;
        applyDrive(drive, world, spec.dt);
        const BugSteering& s = world.steering[1];
        ASSERT_TRUE(s.hasTarget);
        const Vec2 target(s.targetX, s.targetY);
        const double u = reference.nearestU(target);
        EXPECT_LT(distance(path.polytwist.evaluate(u).O, target), 1e-9) << "step " << k;
        // Its arc length along the reference is speed x dt x k, round the loop.
        const double along = reference.lengthAt(u);
        const double expected = std::fmod(stride * k, reference.total());
        EXPECT_NEAR(along, expected, 1e-6) << "step " << k;
        if (k > 0 && expected > 3 * stride) {
            EXPECT_NEAR(along - previous, 3 * stride, 1e-6) << "step " << k;
        }
        previous = along;
    }
}

TEST(DrivePath, AnOpenPathStopsAtItsLastKeyPose) {
    BugPath open = loopPath();
    open.closed = false;
    const Drive drive = makeDrive(worldWithPath(open));
    const DrivenPath& path = drive.paths[0];
    EXPECT_EQ(path.polytwist.segmentCount(), 6);
    EXPECT_EQ(pathPoint(path, path.length()), Vec2(-2, 1));
    EXPECT_EQ(pathPoint(path, path.length() + 100.0), Vec2(-2, 1));
    EXPECT_EQ(pathPoint(path, -3.0), Vec2(0, 0));
    EXPECT_EQ(pathPoint(path, std::numeric_limits<double>::quiet_NaN()), Vec2(0, 0));
    const Vec2 before = pathPoint(path, path.length() - 0.01);
    EXPECT_GT(distance(before, Vec2(-2, 1)), 0.009);
    EXPECT_LT(distance(before, Vec2(-2, 1)), 0.0101);
    // Driven: the target reaches the last key pose and stays there.
    BugWorldSpec spec = worldWithPath(open);
    BugWorld world = worldOf(spec);
    const auto end = static_cast<std::int64_t>(path.length() / (path.speed * spec.dt)) + 1;
    for (const std::int64_t k : {end, end + 1, end + 1000}) {
        world.step = k;
        applyDrive(drive, world, spec.dt);
        EXPECT_EQ(Vec2(world.steering[1].targetX, world.steering[1].targetY), Vec2(-2, 1));
    }
}

TEST(DrivePath, AClosedPathWraps) {
    const Drive drive = makeDrive(worldWithPath(loopPath()));
    const DrivenPath& path = drive.paths[0];
    for (const double s : {0.0, 1.0, 17.5, path.arcLength[3], path.length() - 1e-3}) {
        const Vec2 once = pathPoint(path, s);
        for (const double round : {1.0, 2.0, 7.0, -1.0}) {
            const Vec2 again = pathPoint(path, s + round * path.length());
            EXPECT_NEAR(again.x, once.x, 1e-9) << s << " " << round;
            EXPECT_NEAR(again.y, once.y, 1e-9) << s << " " << round;
        }
    }
    // Round the end: the last segment leads back to the first key pose.
    EXPECT_NEAR(distance(pathPoint(path, path.length() - 1e-6), Vec2(0, 0)), 1e-6, 1e-9);
    EXPECT_EQ(pathPoint(path, path.length()), Vec2(0, 0));
}

// [SECTION] Applying the drive

TEST(DriveApply, EachPathsBugGetsItsTargetBeforeEveryStepAndWalksThePath) {
    BugPath path = loopPath();
    path.speed = 0.15;  // slower than the guide, which keeps up
    const BugWorldSpec spec = worldWithPath(path);
    const Drive drive = makeDrive(spec);
    BugWorld world = worldOf(spec);
    const BugParams params = spec.params();
    double farthest = 0.0;
    for (int k = 0; k < 600; ++k) {
        applyDrive(drive, world, params.dt);
        const Vec2 expected = pathPoint(drive.paths[0], path.speed * params.dt * k);
        EXPECT_EQ(world.steering[1].targetX, expected.x);
        EXPECT_EQ(world.steering[1].targetY, expected.y);
        ASSERT_FALSE(stepWorld(world, params).has_value());
        if (k > 100) farthest = std::max(farthest, distance(headOf(world.bodies[1]), expected));
    }
    EXPECT_LT(farthest, 2.5);                   // the head keeps close behind its target
    EXPECT_FALSE(world.steering[0].hasTarget);  // the other bug is not driven
}

TEST(DriveApply, APathOnABugThatIsNotControlledSetsATargetItIgnores) {
    const BugWorldSpec spec = worldWithPath(loopPath(), Behavior::Idle);
    const Drive drive = makeDrive(spec);
    ASSERT_EQ(drive.paths.size(), 1u);
    BugWorld world = worldOf(spec);
    for (int k = 0; k < 50; ++k) {
        applyDrive(drive, world, spec.dt);
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
    }
    EXPECT_TRUE(world.steering[1].hasTarget);
    EXPECT_EQ(centerOf(world.bodies[1]), Vec2(0, 0));  // idle: it did not move
}

TEST(DriveApply, ARecordingSetsItsBugsTargetStepByStepThenLeavesIt) {
    BugWorldSpec spec;
    BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
    bug.waypoints = {Vec2(9, 9), Vec2(-9, 9)};  // replaced from the first step on
    spec.bugs = {bugAt(Behavior::Idle, 30, 0), bug};
    spec.recording = BugRecording{1, {Vec2(1, 2), std::nullopt, Vec2(1.5, 2.1)}};
    ASSERT_FALSE(validate(spec).has_value());
    const Drive drive = makeDrive(spec);
    EXPECT_EQ(drive.recording, spec.recording);
    BugWorld world = worldOf(spec);
    const auto target = [&] {
        const BugSteering& s = world.steering[1];
        return s.hasTarget ? std::optional<Vec2>(Vec2(s.targetX, s.targetY)) : std::nullopt;
    };
    const std::vector<std::optional<Vec2>> expected = {Vec2(1, 2), std::nullopt, Vec2(1.5, 2.1),
                                                       Vec2(1.5, 2.1), Vec2(1.5, 2.1)};
    for (std::size_t k = 0; k < expected.size(); ++k) {
        applyDrive(drive, world, spec.dt);
        EXPECT_EQ(target(), expected[k]) << "step " << k;
        EXPECT_EQ(world.steering[1].waypointCount, 0u);
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
    }
    // Steering by hand with setTarget, entry by entry, gives the same world bit for bit.
    BugWorld byHand = worldOf(spec);
    for (std::size_t k = 0; k < expected.size(); ++k) {
        if (k < spec.recording->targets.size()) setTarget(byHand, 1, spec.recording->targets[k]);
        ASSERT_FALSE(stepWorld(byHand, spec.params()).has_value());
    }
    EXPECT_EQ(stateHash(byHand), stateHash(world));
}

TEST(DriveApply, ADriveWithoutPathsOrRecordingChangesNothing) {
    const BugWorldSpec spec = busyWorld();
    const Drive drive = makeDrive(spec);
    EXPECT_TRUE(drive.paths.empty());
    EXPECT_FALSE(drive.recording.has_value());
    BugWorld driven = worldOf(spec), plain = worldOf(spec);
    for (int k = 0; k < 100; ++k) {
        applyDrive(drive, driven, spec.dt);
        ASSERT_FALSE(stepWorld(driven, spec.params()).has_value());
        ASSERT_FALSE(stepWorld(plain, spec.params()).has_value());
    }
    EXPECT_EQ(stateHash(driven), stateHash(plain));
}

TEST(DriveApply, BugsTheWorldDoesNotHaveAreSkipped) {
    BugWorldSpec spec = worldWithPath(loopPath());  // bug 1 follows the path
    spec.bugs[0].behavior = Behavior::Controlled;
    spec.recording = BugRecording{0, {Vec2(1, 1)}};
    const Drive drive = makeDrive(spec);
    BugWorldSpec fewer = spec;
    fewer.bugs.pop_back();
    fewer.recording.reset();
    BugWorld world = worldOf(fewer);  // only bug 0
    applyDrive(drive, world, 1.0);
    ASSERT_EQ(world.bugCount(), 1u);
    EXPECT_EQ(Vec2(world.steering[0].targetX, world.steering[0].targetY), Vec2(1, 1));
}

// [SECTION] Allocation

TEST(DriveAllocation, ApplyDriveAllocatesNothing) {
    BugWorldSpec spec = worldWithPath(loopPath());
    BugSpec recorded = bugAt(Behavior::Controlled, -20, -20);
    spec.bugs.push_back(recorded);
    spec.recording = BugRecording{2, std::vector<std::optional<Vec2>>(300)};
    for (std::size_t k = 0; k < 300; k += 2)
        spec.recording->targets[k] = Vec2(-20.0 + 0.01 * static_cast<double>(k), -18.0);
    const Drive drive = makeDrive(spec);
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 5);  // the step's buffers grown
    const AllocationScope scope;
    for (int k = 0; k < 400; ++k) {
        applyDrive(drive, world, spec.dt);
        world.step += 1;  // the drive alone: the path and, while it lasts, the recording
    }
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_TRUE(world.steering[1].hasTarget);
}

// [SECTION] The shipped preset

TEST(DriveShippedPreset, PathWalkYourBugWalksItsStadiumAndTheFollowersFallInBehind) {
    const PresetLoadResult r = loadPreset(kPresetFolder / "path-walk.json");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_TRUE(r.preset->bugs.has_value());
    const BugWorldSpec& spec = *r.preset->bugs;
    ASSERT_GE(spec.bugs.size(), 4u);
    EXPECT_EQ(spec.bugs[0].behavior, Behavior::Controlled);
    ASSERT_TRUE(spec.bugs[0].path.has_value());
    EXPECT_TRUE(spec.bugs[0].path->closed);
    const Drive drive = makeDrive(spec);
    ASSERT_EQ(drive.paths.size(), 1u);
    const DrivenPath& path = drive.paths[0];
    // Straights and half-turns: twists of angle 0 and pi.
    for (int k = 0; k < path.polytwist.segmentCount(); ++k) {
        const double angle = path.polytwist.twist(k).angle;
        EXPECT_TRUE(angle == 0.0 || angle == kPi) << k;
    }
    BugWorld world = worldOf(spec);
    const BugParams params = spec.params();
    const std::span<const Pose2> keys = path.polytwist.keyPoses();
    std::vector<double> closest(keys.size(), 1e9);
    double farthestFromTarget = 0.0, longestGap = 0.0, idleMoved = 0.0;
    const int lap = static_cast<int>(path.length() / (path.speed * params.dt));
    for (int k = 0; k < 2 * lap; ++k) {
        applyDrive(drive, world, params.dt);
        ASSERT_FALSE(stepWorld(world, params).has_value());
        const Vec2 head = headOf(world.bodies[0]);
        if (k > 100)
            farthestFromTarget = std::max(
                farthestFromTarget,
                distance(head, Vec2(world.steering[0].targetX, world.steering[0].targetY)));
        for (std::size_t i = 0; i < keys.size(); ++i)
            closest[i] = std::min(closest[i], distance(head, keys[i].O));
        for (std::size_t i = 1; i < 3; ++i)
            longestGap = std::max(
                longestGap, distance(centerOf(world.bodies[i - 1]), centerOf(world.bodies[i])));
    }
    for (std::size_t i = 3; i < spec.bugs.size(); ++i)
        idleMoved = std::max(idleMoved, distance(centerOf(world.bodies[i]), spec.bugs[i].position));
    EXPECT_LT(farthestFromTarget, 2.0);  // the bug keeps up with its target
    for (std::size_t i = 0; i < keys.size(); ++i)
        EXPECT_LT(closest[i], 1.5) << "key pose " << i;  // and passes every key pose
    EXPECT_LT(longestGap, 6.0);                          // the followers keep in line
    EXPECT_GT(idleMoved, 0.3);                           // the idle bugs are nudged aside
    EXPECT_LT(idleMoved, 3.0);
}
