// Polyscrews: interpolation of the key poses, the global parameter, closed loops, half-turn
// continuity, the decoupled variant, and no allocation when sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "motion/polyscrew.h"
#include "support/alloc_counter.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::poseDistance;
using motionlab::test::Random;

namespace {

std::vector<Pose> randomPoses(Random& rng, int n) {
    std::vector<Pose> poses;
    for (int i = 0; i < n; ++i)
        poses.push_back(rng.pose(5));
    return poses;
}

}  // namespace

TEST(Polyscrew, PassesThroughEveryKeyPoseAtItsParameter) {
    Random rng(41);
    for (bool closed : {false, true}) {
        const std::vector<Pose> keys = randomPoses(rng, 7);
        const Polyscrew motion(keys, closed);
        const int m = motion.segmentCount();
        EXPECT_EQ(m, closed ? 7 : 6);
        for (int k = 0; k <= m; ++k) {
            const Pose expected = keys[static_cast<std::size_t>(k % 7)];
            EXPECT_LT(poseDistance(motion.evaluate(static_cast<double>(k) / m), expected, 10.0),
                      1e-12)
                << "closed " << closed << " k " << k;
        }
    }
}

TEST(Polyscrew, EachSegmentIsTheScrewBetweenItsKeyPoses) {
    Random rng(42);
    const std::vector<Pose> keys = randomPoses(rng, 5);
    const Polyscrew motion(keys, false);
    for (int k = 0; k < 4; ++k) {
        const Screw screw =
            makeScrew(keys[static_cast<std::size_t>(k)], keys[static_cast<std::size_t>(k + 1)]);
        for (double t : {0.1, 0.5, 0.9}) {
            const double u = (k + t) / 4.0;
            EXPECT_LT(poseDistance(motion.evaluate(u), screw.evaluate(t), 10.0), 1e-13);
        }
    }
}

TEST(Polyscrew, OpenMotionsClampAndClosedMotionsWrap) {
    Random rng(43);
    const std::vector<Pose> keys = randomPoses(rng, 4);
    const Polyscrew open(keys, false), loop(keys, true);
    EXPECT_LT(poseDistance(open.evaluate(-0.5), keys.front()), 1e-15);
    EXPECT_LT(poseDistance(open.evaluate(1.5), keys.back(), 10.0), 1e-12);
    EXPECT_LT(poseDistance(loop.evaluate(1.3), loop.evaluate(0.3), 10.0), 1e-12);
    EXPECT_LT(poseDistance(loop.evaluate(-0.25), loop.evaluate(0.75), 10.0), 1e-12);
    // The closing segment joins the last key pose back to the first.
    EXPECT_LT(poseDistance(loop.evaluate(0.999999999), keys.front(), 10.0), 1e-7);
    int segment = -1;
    double t = -1;
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
        loop.locate(bad, segment, t);
        EXPECT_EQ(segment, 0);
        EXPECT_EQ(t, 0.0);
    }
    EXPECT_EQ(poseDistance(open.evaluate(std::numeric_limits<double>::infinity()), keys.back()),
              0.0);
}

TEST(Polyscrew, FewerThanTwoKeyPosesGiveAConstantMotion) {
    const Polyscrew empty;
    EXPECT_EQ(empty.segmentCount(), 0);
    EXPECT_EQ(poseDistance(empty.evaluate(0.5), Pose::identity()), 0.0);
    Random rng(44);
    const std::vector<Pose> one = randomPoses(rng, 1);
    const Polyscrew single(one, true);
    EXPECT_EQ(single.segmentCount(), 0);
    EXPECT_EQ(poseDistance(single.evaluate(0.7), one[0]), 0.0);
}

TEST(Polyscrew, ConsecutiveHalfTurnsKeepTheirAxisDirection) {
    // Two exact half-turns about X in a row: the second must not flip to -X.
    Pose a;
    Pose b;
    b.J = Vec3(0, -1, 0);
    b.K = Vec3(0, 0, -1);
    b.O = Vec3(1, 0, 0);
    Pose c;
    c.O = Vec3(2, 0, 0);
    const std::vector<Pose> keys = {a, b, c};
    const Polyscrew motion(keys, false);
    EXPECT_EQ(motion.screw(0).angle, kPi);
    EXPECT_EQ(motion.screw(1).angle, kPi);
    EXPECT_GT(glm::dot(motion.screw(0).axisDirection, motion.screw(1).axisDirection), 0.99);
}

TEST(Polyscrew, DecoupledModeInterpolatesPositionsLinearly) {
    Random rng(45);
    const std::vector<Pose> keys = randomPoses(rng, 4);
    const Polyscrew screw(keys, false, Interpolation::Screw);
    const Polyscrew decoupled(keys, false, Interpolation::Decoupled);
    EXPECT_EQ(decoupled.segmentCount(), 3);
    for (int k = 0; k <= 3; ++k) {
        EXPECT_LT(
            poseDistance(decoupled.evaluate(k / 3.0), keys[static_cast<std::size_t>(k)], 10.0),
            1e-12);
    }
    const Pose mid = decoupled.evaluate(0.5);  // the middle of segment 1
    EXPECT_LT(glm::length(mid.O - 0.5 * (keys[1].O + keys[2].O)), 1e-13);
    EXPECT_GT(poseDistance(mid, screw.evaluate(0.5)), 1e-3);
}

TEST(Polyscrew, SamplingAllocatesNothing) {
    Random rng(46);
    const std::vector<Pose> keys = randomPoses(rng, 20);
    for (Interpolation mode : {Interpolation::Screw, Interpolation::Decoupled}) {
        const Polyscrew motion(keys, true, mode);
        double sum = 0.0;
        test::AllocationScope scope;
        for (int i = 0; i <= 10000; ++i)
            sum += motion.evaluate(i / 10000.0).O.x;
        EXPECT_EQ(scope.count(), 0u);
        EXPECT_TRUE(std::isfinite(sum));
    }
    const Screw screw = makeScrew(keys[0], keys[1]);
    std::vector<Vec3> helix(256);
    test::AllocationScope scope;
    sampleHelix(screw, Vec3(1, 2, 3), 0, 1, helix);
    EXPECT_EQ(scope.count(), 0u);
}

TEST(Polyscrew, TheAllocationCounterSeesAllocations) {
    // Guards the test above: the counter must count.
    test::AllocationScope scope;
    std::vector<int> v(100);
    EXPECT_GE(scope.count(), 1u);
    EXPECT_EQ(v.size(), 100u);
}
