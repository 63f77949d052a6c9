// The lecture's force profiles and friction (bugs/forces.h): repulsion and attraction, friction
// that never reverses a velocity, and an unforced bug that comes to rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bugs/forces.h"
#include "support/bugs_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

TEST(BugForces, RepulsionFadesLinearlyToZeroAtItsRadiusAndPushesAway) {
    for (const double r : {0.5, 2.0, 4.0, 4.99}) {
        const Vec2 v(0.6 * r, -0.8 * r);  // length r
        const Vec2 push = repulsionProfile(v, 5.0);
        EXPECT_NEAR(std::hypot(push.x, push.y), 5.0 - r, 1e-12) << r;
        EXPECT_NEAR(push.x / (5.0 - r), 0.6, 1e-12);
        EXPECT_NEAR(push.y / (5.0 - r), -0.8, 1e-12);
    }
    EXPECT_EQ(repulsionProfile(Vec2(5.0, 0.0), 5.0), Vec2(0.0, 0.0));
    EXPECT_EQ(repulsionProfile(Vec2(3.0, 4.0), 5.0), Vec2(0.0, 0.0));  // |V| = 5 exactly
    EXPECT_EQ(repulsionProfile(Vec2(30.0, 40.0), 5.0), Vec2(0.0, 0.0));
    EXPECT_EQ(repulsionProfile(Vec2(0.0, 0.0), 5.0), Vec2(0.0, 0.0));  // no direction
}

TEST(BugForces, AttractionIsTheSpringVectorUntilItBreaksAtItsRadius) {
    EXPECT_EQ(attractionProfile(Vec2(1.0, -2.0), 3.0), Vec2(1.0, -2.0));
    EXPECT_EQ(attractionProfile(Vec2(2.99, 0.0), 3.0), Vec2(2.99, 0.0));
    EXPECT_EQ(attractionProfile(Vec2(0.0, 3.0), 3.0), Vec2(0.0, 0.0));  // breaks at d
    EXPECT_EQ(attractionProfile(Vec2(2.4, 1.8), 3.0), Vec2(0.0, 0.0));  // |V| = 3
    EXPECT_EQ(attractionProfile(Vec2(10.0, 0.0), 3.0), Vec2(0.0, 0.0));
    // The magnitude grows with the distance up to the break.
    double last = 0.0;
    for (double r = 0.1; r < 3.0; r += 0.1) {
        const Vec2 a = attractionProfile(Vec2(r, 0.0), 3.0);
        EXPECT_GT(a.x, last);
        last = a.x;
    }
}

TEST(BugForces, FrictionNeverReversesAVelocityAndRemovesExactlyItsLoss) {
    Random rng(5);
    for (int i = 0; i < 10000; ++i) {
        const double vx0 = rng.uniform(-3, 3), vy0 = rng.uniform(-3, 3);
        const double loss = rng.uniform(0, 2);
        double vx = vx0, vy = vy0;
        applyLinearFriction(vx, vy, loss);
        // The same direction (or zero), never longer.
        EXPECT_GE(vx * vx0, 0.0);
        EXPECT_GE(vy * vy0, 0.0);
        EXPECT_NEAR(vx * vy0 - vy * vx0, 0.0, 1e-12);
        const double before = std::hypot(vx0, vy0), after = std::hypot(vx, vy);
        EXPECT_NEAR(after, std::max(0.0, before - loss), 1e-12);
        if (before < loss) {
            EXPECT_EQ(after, 0.0);
        }

        const double w0 = rng.uniform(-1, 1);
        double w = w0;
        applyAngularFriction(w, loss / 4);
        EXPECT_GE(w * w0, 0.0);
        EXPECT_NEAR(std::abs(w), std::max(0.0, std::abs(w0) - loss / 4), 1e-15);
    }
}

TEST(BugForces, AnUnforcedBugStopsWithinItsSpeedOverTheFrictionInSteps) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0)};
    BugWorld world = worldOf(spec);
    world.bodies[0].vx = 1.8;
    world.bodies[0].vy = -1.5;  // speed 2.343
    world.bodies[0].omega = 0.33;
    const double speed = std::hypot(1.8, -1.5);
    const int bound = static_cast<int>(std::ceil(speed / spec.physics.linearFriction));
    int stopped = -1;
    for (int step = 1; step <= bound + 5; ++step) {
        run(world, spec.params(), 1);
        const BugBody& b = world.bodies[0];
        ASSERT_GE(b.vx, 0.0);  // never reversed
        ASSERT_LE(b.vy, 0.0);
        ASSERT_GE(b.omega, 0.0);
        if (stopped < 0 && b.vx == 0.0 && b.vy == 0.0) stopped = step;
    }
    EXPECT_GT(stopped, 0);
    EXPECT_LE(stopped, bound);
    EXPECT_EQ(world.bodies[0].omega, 0.0);
    const Vec2 rest = centerOf(world.bodies[0]);
    run(world, spec.params(), 10);
    EXPECT_EQ(centerOf(world.bodies[0]), rest);
}
