// Feet and gait: toe-down feet stay put, swings land on their targets in bounded time, feet stay
// near their zones, and the coordination rules hold.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bugs/gait.h"
#include "support/bugs_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// A controlled bug walking a loop of waypoints (straight runs and turns), alone.
BugWorldSpec walker(LegCoordination coordination = LegCoordination::Independent,
                    SwingMapping mapping = SwingMapping::Linear, double dt = 1.0) {
    BugWorldSpec spec;
    spec.dt = dt;
    spec.seed = 3;
    spec.gait.coordination = coordination;
    spec.gait.mapping = mapping;
    BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
    bug.waypoints = {Vec2(15, 0), Vec2(15, 10), Vec2(-5, 12), Vec2(-3, -6)};
    spec.bugs = {bug};
    return spec;
}

bool isUp(const Foot& f) {
    return f.state == FootState::ToeUp;
}

}  // namespace

TEST(BugGait, AToeDownFootNeverMovesInTheWorld) {
    const BugWorldSpec spec = walker();
    BugWorld world = worldOf(spec);
    std::vector<Foot> before = world.feet;
    int stillSteps = 0;
    for (int step = 0; step < 500; ++step) {
        run(world, spec.params(), 1);
        for (std::size_t k = 0; k < world.feet.size(); ++k) {
            const Foot& now = world.feet[k];
            if (!isUp(now)) {
                EXPECT_EQ(now.z, 0.0);
            }
            if (!isUp(now) && !isUp(before[k])) {
                ASSERT_EQ(now.x, before[k].x) << "foot " << k << " step " << world.step;
                ASSERT_EQ(now.y, before[k].y) << "foot " << k << " step " << world.step;
                ++stillSteps;
            }
        }
        before = world.feet;
    }
    EXPECT_GT(stillSteps, 1000);
}

TEST(BugGait, EverySwingLandsOnItsTargetWithinABoundedNumberOfSteps) {
    for (const SwingMapping mapping : kSwingMappings) {
        for (const double dt : {1.0, 0.5}) {
            const BugWorldSpec spec = walker(LegCoordination::Independent, mapping, dt);
            const GaitParams& gait = spec.gait;
            BugWorld world = worldOf(spec);
            const int bound =
                static_cast<int>(std::ceil(std::sqrt(8 * gait.stepHeight / gait.gravity) / dt)) + 1;
            std::vector<int> liftedAt(world.feet.size(), -1);
            int swings = 0, longest = 0;
            for (int step = 1; step <= static_cast<int>(400 / dt); ++step) {
                const std::vector<Foot> before = world.feet;
                run(world, spec.params(), 1);
                const BugBody& body = world.bodies[0];
                for (std::size_t k = 0; k < world.feet.size(); ++k) {
                    const Foot& f = world.feet[k];
                    if (isUp(f)) {
                        EXPECT_GE(f.z, 0.0);
                        EXPECT_LE(f.z, gait.stepHeight * (1 + 1e-12));
                    }
                    if (!isUp(before[k]) && isUp(f)) liftedAt[k] = step;
                    if (isUp(before[k]) && !isUp(f)) {
                        ASSERT_GE(liftedAt[k], 0);
                        const int up = step - liftedAt[k];
                        longest = std::max(longest, up);
                        EXPECT_LE(up, bound);
                        // Landed on the target, in the hip's frame, on the floor.
                        const Swing& s = world.swings[k];
                        const Vec2 local =
                            inHipFrame(body, gait, static_cast<int>(k), Vec2(f.x, f.y));
                        EXPECT_NEAR(local.x, s.targetX, 1e-12);
                        EXPECT_NEAR(local.y, s.targetY, 1e-12);
                        EXPECT_EQ(f.z, 0.0);
                        // The target is on the edge of the zone.
                        const Vec2 g = restPoint(gait, static_cast<int>(k));
                        EXPECT_NEAR(distance(Vec2(s.targetX, s.targetY), g), gait.zoneRadius,
                                    1e-12);
                        ++swings;
                    }
                }
            }
            EXPECT_GT(swings, 50) << swingMappingName(mapping) << " dt " << dt;
            EXPECT_GE(longest, 2);
        }
    }
}

TEST(BugGait, FeetStayWithinTheirZonePlusTheHipFramesMotionOverOneStep) {
    const BugWorldSpec spec = walker();
    const GaitParams& gait = spec.gait;
    BugWorld world = worldOf(spec);
    const auto offset = [&](const BugBody& b, int k) {
        const Foot& f = world.feet[static_cast<std::size_t>(k)];
        return distance(inHipFrame(b, gait, k, Vec2(f.x, f.y)), restPoint(gait, k));
    };
    std::vector<bool> wasInside(static_cast<std::size_t>(gait.legs), true);
    double farthest = 0.0;
    int checked = 0;
    for (int step = 0; step < 800; ++step) {
        const BugBody before = world.bodies[0];
        run(world, spec.params(), 1);
        const BugBody& b = world.bodies[0];
        const double moved = distance(centerOf(b), centerOf(before));
        const double turned = std::abs(std::remainder(b.heading - before.heading, 2 * kPi));
        for (int k = 0; k < gait.legs; ++k) {
            const auto i = static_cast<std::size_t>(k);
            const Foot& f = world.feet[i];
            const double off = offset(b, k);
            farthest = std::max(farthest, off);
            if (f.state == FootState::ToeDown && wasInside[i]) {
                // A toe-down foot moves in its hip's frame only as the frame moves: by at most
                // the centre's travel plus the turn times the foot's distance from the centre.
                const double frame = moved + turned * distance(Vec2(f.x, f.y), centerOf(b));
                EXPECT_LE(off, gait.zoneRadius + frame + 1e-12) << "leg " << k << " step " << step;
                ++checked;
            }
            if (f.state == FootState::ToeUp) {
                // A swing runs straight from the lift-off point to a point on the zone's edge.
                const Swing& s = world.swings[i];
                const double start = distance(Vec2(s.startX, s.startY), restPoint(gait, k));
                EXPECT_LE(off, std::max(start, gait.zoneRadius) + 1e-12);
            }
            // A foot outside its zone lifts this step; one still down is inside or just landed.
            wasInside[i] = f.state == FootState::ToeUp || off <= gait.zoneRadius + 1e-12;
        }
    }
    EXPECT_GT(checked, 2000);
    EXPECT_GT(farthest, gait.zoneRadius);  // the feet do step over the edge before lifting
}

TEST(BugGait, NoNeighborLiftNeverLiftsTwoNeighborsTogether) {
    const BugWorldSpec spec = walker(LegCoordination::NoNeighborLift);
    BugWorld world = worldOf(spec);
    const int n = spec.gait.legs;
    int lifts = 0;
    std::vector<Foot> before = world.feet;
    for (int step = 0; step < 800; ++step) {
        run(world, spec.params(), 1);
        for (int k = 0; k < n; ++k) {
            const auto a = static_cast<std::size_t>(k), b = static_cast<std::size_t>((k + 1) % n);
            ASSERT_FALSE(isUp(world.feet[a]) && isUp(world.feet[b]))
                << "legs " << a << " and " << b << " at step " << world.step;
            if (isUp(world.feet[a]) && !isUp(before[a])) ++lifts;
        }
        before = world.feet;
    }
    EXPECT_GT(lifts, 100);  // it still walks
}

TEST(BugGait, TripodLiftsTheEvenAndTheOddLegsInTurn) {
    const BugWorldSpec spec = walker(LegCoordination::Tripod);
    BugWorld world = worldOf(spec);
    const int n = spec.gait.legs;
    std::vector<int> groups;  // the group of each lift, in order
    std::vector<Foot> before = world.feet;
    for (int step = 0; step < 800; ++step) {
        run(world, spec.params(), 1);
        int liftedGroup = -1;
        for (int k = 0; k < n; ++k) {
            const auto a = static_cast<std::size_t>(k);
            if (!isUp(world.feet[a])) continue;
            // Everything up belongs to one group.
            for (int j = 0; j < n; ++j)
                if (isUp(world.feet[static_cast<std::size_t>(j)])) {
                    ASSERT_EQ(j % 2, k % 2);
                }
            if (!isUp(before[a])) {
                EXPECT_TRUE(liftedGroup < 0 || liftedGroup == k % 2);
                liftedGroup = k % 2;
            }
        }
        if (liftedGroup >= 0) groups.push_back(liftedGroup);
        before = world.feet;
    }
    ASSERT_GT(groups.size(), 20u);
    for (std::size_t i = 1; i < groups.size(); ++i)
        EXPECT_NE(groups[i], groups[i - 1]) << "lift " << i;
}

TEST(BugGait, ALinearSwingMovesAtConstantSpeedAndFallsUnderConstantGravity) {
    GaitParams gait;
    gait.stepHeight = 10.0;  // high enough that the swing keeps swing_speed
    BugWorldSpec spec = walker();
    spec.gait = gait;
    BugWorld world = worldOf(spec);
    // Follow foot 0 through one whole swing, in its hip's frame.
    std::vector<Vec2> path;
    std::vector<double> heights;
    bool done = false;
    for (int step = 0; step < 400 && !done; ++step) {
        run(world, spec.params(), 1);
        const Foot& f = world.feet[0];
        if (isUp(f)) {
            path.push_back(inHipFrame(world.bodies[0], gait, 0, Vec2(f.x, f.y)));
            heights.push_back(f.z);
        } else if (!path.empty() && path.size() >= 4) {
            done = true;
        } else {
            path.clear();
            heights.clear();
        }
    }
    ASSERT_TRUE(done);
    // The first sample is the lift-off point, at rest; then equal strides.
    for (std::size_t i = 2; i < path.size(); ++i) {
        EXPECT_NEAR(distance(path[i], path[i - 1]), gait.swingSpeed * spec.dt, 1e-9) << i;
        // z'' = -gravity: equal second differences of -gravity dt^2.
        EXPECT_NEAR(heights[i] - 2 * heights[i - 1] + heights[i - 2], -gait.gravity, 1e-12) << i;
    }
}

TEST(BugGait, SwingMappingsRunFromZeroToOneAndTheEasedOnesStartAndEndAtRest) {
    for (const SwingMapping m : kSwingMappings) {
        EXPECT_EQ(mapSwingPhase(m, 0.0), 0.0) << swingMappingName(m);
        EXPECT_NEAR(mapSwingPhase(m, 1.0), 1.0, 1e-15) << swingMappingName(m);
        EXPECT_NEAR(mapSwingPhase(m, 0.5), 0.5, 1e-15) << swingMappingName(m);
        double last = 0.0;
        for (int i = 1; i <= 100; ++i) {
            const double v = mapSwingPhase(m, i / 100.0);
            EXPECT_GT(v, last);
            last = v;
        }
        const double h = 1e-6;
        const double startSlope = mapSwingPhase(m, h) / h;
        const double endSlope = (1.0 - mapSwingPhase(m, 1.0 - h)) / h;
        if (m == SwingMapping::Linear) {
            EXPECT_NEAR(startSlope, 1.0, 1e-9);
            EXPECT_NEAR(endSlope, 1.0, 1e-9);
        } else {
            EXPECT_LT(startSlope, 1e-4) << swingMappingName(m);
            EXPECT_LT(endSlope, 1e-4) << swingMappingName(m);
        }
    }
}

TEST(BugGait, ASwingIsSlowerThanSwingSpeedOnlyIfItWouldLiftHigherThanStepHeight) {
    GaitParams gait;  // speed 0.25, height 0.3, gravity 0.1: the longest swing is sqrt(24) frames
    EXPECT_DOUBLE_EQ(longestSwing(gait), std::sqrt(24.0));
    EXPECT_DOUBLE_EQ(swingDuration(gait, 0.5), 2.0);
    EXPECT_DOUBLE_EQ(swingDuration(gait, 1.0), 4.0);
    EXPECT_DOUBLE_EQ(swingDuration(gait, 2.0), std::sqrt(24.0));
    // The ballistic arc of the longest swing peaks exactly at step_height.
    const double t = longestSwing(gait);
    EXPECT_NEAR(swingHeight(gait, t, 0.5), gait.stepHeight, 1e-15);
    EXPECT_LT(swingHeight(gait, 4.0, 0.5), gait.stepHeight);
}

TEST(BugGait, AStandingBugDoesNotStep) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0)};
    BugWorld world = worldOf(spec);
    const std::vector<Foot> start = world.feet;
    run(world, spec.params(), 100);
    for (std::size_t k = 0; k < start.size(); ++k) {
        EXPECT_FALSE(isUp(world.feet[k]));
        EXPECT_EQ(world.feet[k].x, start[k].x);
    }
}

TEST(BugGait, FeetStartToeDownInsideTheirZones) {
    BugWorldSpec spec = walker();
    spec.gait.legs = 8;
    BugWorld world = worldOf(spec);
    ASSERT_EQ(world.feet.size(), 8u);
    double spread = 0.0;
    for (int k = 0; k < 8; ++k) {
        const Foot& f = world.feet[static_cast<std::size_t>(k)];
        EXPECT_FALSE(isUp(f));
        const double off = distance(inHipFrame(world.bodies[0], spec.gait, k, Vec2(f.x, f.y)),
                                    restPoint(spec.gait, k));
        EXPECT_LE(off, spec.gait.zoneRadius);
        spread = std::max(spread, off);
    }
    EXPECT_GT(spread, 0.0);  // placed at random (from the seed), not all at the rest points
}
