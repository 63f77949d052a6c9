// Polytwists, the planar screws: the planar case of the screw, the fixed centre, the shorter
// turn, pure translations and a path through planar key poses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "math/pose.h"
#include "motion/polytwist.h"
#include "motion/screw.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::poseDistance;
using motionlab::test::Random;

TEST(Polytwist, IsThePlanarCaseOfTheScrew) {
    Random rng(47);
    for (int i = 0; i < 200; ++i) {
        const Pose2 a{Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(-4, 4)};
        const Pose2 b{Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), rng.uniform(-4, 4)};
        const auto lift = [](const Pose2& p) {
            Pose q = Pose::fromPositionRotation(
                Vec3(p.O, 0), Quat(std::cos(p.heading / 2), 0, 0, std::sin(p.heading / 2)));
            return q;
        };
        const Twist twist = makeTwist(a, b);
        const Screw screw = makeScrew(lift(a), lift(b));
        EXPECT_NEAR(std::abs(twist.angle), screw.angle, 1e-12);
        EXPECT_NEAR(screw.distance, 0.0, 1e-12);
        if (screw.angle > 1e-6) {
            EXPECT_NEAR(glm::length(Vec3(twist.center, 0) - screw.axisPoint), 0.0, 1e-9);
        }
        for (double t : {-0.5, 0.3, 1.0, 1.125}) {
            const Pose2 p = twist.evaluate(t);
            EXPECT_LT(poseDistance(lift(p), screw.evaluate(t), 10.0), 1e-12);
        }
    }
}

TEST(Polytwist, TheCenterStaysFixedAndPointsMoveOnCircles) {
    const Pose2 a{Vec2(1, 0), 0.0}, b{Vec2(0, 1), kPi / 2};  // a quarter turn about the origin
    const Twist twist = makeTwist(a, b);
    EXPECT_NEAR(twist.angle, kPi / 2, 1e-15);
    EXPECT_NEAR(glm::length(twist.center), 0.0, 1e-15);
    for (double t : {0.0, 0.25, 0.5, 1.0}) {
        EXPECT_NEAR(glm::length(twist.movePoint(twist.center, t) - twist.center), 0.0, 1e-15);
        const Vec2 p = twist.evaluate(t).O;
        EXPECT_NEAR(glm::length(p), 1.0, 1e-15);
        EXPECT_NEAR(std::atan2(p.y, p.x), t * kPi / 2, 1e-15);
    }
}

TEST(Polytwist, TakesTheShorterTurnAndHandlesTranslation) {
    const Twist turn = makeTwist(Pose2{Vec2(0), 3.0}, Pose2{Vec2(0), -3.0});  // 0.28 rad, not 6
    EXPECT_NEAR(turn.angle, 2 * kPi - 6.0, 1e-14);
    const Twist slide = makeTwist(Pose2{Vec2(1, 2), 0.5}, Pose2{Vec2(4, -2), 0.5});
    EXPECT_TRUE(slide.isTranslation());
    EXPECT_NEAR(glm::length(slide.evaluate(0.5).O - Vec2(2.5, 0)), 0.0, 1e-15);
    const std::vector<Pose2> keys = {{Vec2(0), 0}, {Vec2(2, 0), 1}, {Vec2(2, 2), 2}};
    const Polytwist path(keys, false);
    EXPECT_EQ(path.segmentCount(), 2);
    EXPECT_NEAR(glm::length(path.evaluate(0.5).O - Vec2(2, 0)), 0.0, 1e-14);
    EXPECT_NEAR(path.evaluate(1.0).heading, 2.0, 1e-14);
}
