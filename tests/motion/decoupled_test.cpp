// Decoupled interpolation: the origin on a straight line, the frame by slerp, and unlike the
// screw, a motion that depends on the object frame.
#include <gtest/gtest.h>

#include "math/pose.h"
#include "math/quaternion.h"
#include "motion/decoupled.h"
#include "motion/screw.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::poseDistance;
using motionlab::test::quatDistance;
using motionlab::test::Random;

TEST(Decoupled, MovesTheOriginOnAStraightLineAndSlerpsTheFrame) {
    Random rng(29);
    for (int i = 0; i < 100; ++i) {
        const Pose a = rng.pose(), b = rng.pose();
        EXPECT_LT(poseDistance(makeDecoupledSegment(a, b).evaluate(0.0), a), 1e-15 * 16);
        EXPECT_LT(poseDistance(makeDecoupledSegment(a, b).evaluate(1.0), b, 10.0), 1e-14);
        const double t = rng.uniform(-0.5, 1.5);
        const Pose m = makeDecoupledSegment(a, b).evaluate(t);
        EXPECT_LT(glm::length(m.O - (a.O + t * (b.O - a.O))), 1e-13);
        EXPECT_LT(quatDistance(m.rotation(), slerp(a.rotation(), b.rotation(), t)), 1e-14);
    }
}

TEST(Decoupled, DependsOnTheObjectFrameWhereTheScrewDoesNot) {
    Random rng(30);
    const Pose a = rng.pose(), b = rng.pose();
    Pose g = rng.pose();
    g.O = Vec3(3, 0, 0);  // an object frame away from the body's origin
    const Pose viaFrame = makeDecoupledSegment(a * g, b * g).evaluate(0.5) * g.inverse();
    EXPECT_GT(poseDistance(viaFrame, makeDecoupledSegment(a, b).evaluate(0.5)), 1e-3);
    const Screw s = makeScrew(a, b), sg = makeScrew(a * g, b * g);
    EXPECT_LT(poseDistance(sg.evaluate(0.5) * g.inverse(), s.evaluate(0.5), 10.0), 1e-13);
}
