// Poses: frames, composition, local rotations, and the conversions to and from quaternions, each
// checked against a closed form or a second formulation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "math/pose.h"
#include "math/quaternion.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::axisAngle;
using motionlab::test::poseDistance;
using motionlab::test::quatDistance;
using motionlab::test::Random;
using motionlab::test::rotationAngle;

namespace {

// Rodrigues' formula, written independently of quaternions.
Vec3 rodrigues(const Vec3& axis, double angle, const Vec3& v) {
    const Vec3 k = glm::normalize(axis);
    return v * std::cos(angle) + glm::cross(k, v) * std::sin(angle) +
           k * glm::dot(k, v) * (1 - std::cos(angle));
}

}  // namespace

TEST(Pose, IdentityMapsPointsToThemselves) {
    const Pose p = Pose::identity();
    EXPECT_TRUE(p.isValid());
    EXPECT_EQ(p.transformPoint(Vec3(1, 2, 3)), Vec3(1, 2, 3));
}

TEST(Pose, FromPositionRotationRotatesLikeRodrigues) {
    Random rng(21);
    for (int i = 0; i < 200; ++i) {
        const Vec3 axis = rng.unitVec();
        const double angle = rng.uniform(-4, 4);
        const Vec3 o = rng.vec(-5, 5), v = rng.vec(-2, 2);
        const Pose p = Pose::fromPositionRotation(o, axisAngle(axis, angle));
        EXPECT_TRUE(p.isValid(1e-14));
        EXPECT_NEAR(glm::length(p.transformPoint(v) - (o + rodrigues(axis, angle, v))), 0.0, 1e-14);
        EXPECT_NEAR(glm::length(rotate(axisAngle(axis, angle), v) - rodrigues(axis, angle, v)), 0.0,
                    1e-14);
    }
}

TEST(Pose, FromPositionRotationNormalizesTheQuaternion) {
    const Quat q = axisAngle(Vec3(1, 2, 3), 1.0);
    const Pose unit = Pose::fromPositionRotation(Vec3(0), q);
    const Pose scaled =
        Pose::fromPositionRotation(Vec3(0), Quat(3 * q.w, 3 * q.x, 3 * q.y, 3 * q.z));
    EXPECT_LT(poseDistance(unit, scaled), 1e-15);
}

TEST(Pose, QuaternionRoundTripsThroughTheFrame) {
    Random rng(22);
    for (int i = 0; i < 1000; ++i) {
        const Quat q = rng.quat();
        const Pose p = Pose::fromPositionRotation(Vec3(0), q);
        const Quat back = p.rotation();
        EXPECT_GE(back.w, 0.0);
        EXPECT_LT(quatDistance(back, q), 1e-15 * 8);
    }
}

TEST(Pose, HalfTurnQuaternionsRoundTripWithAPositiveLeadingComponent) {
    Random rng(23);
    for (int i = 0; i < 200; ++i) {
        const Vec3 axis = rng.unitVec();
        const Pose p = Pose::fromPositionRotation(Vec3(0), axisAngle(axis, kPi));
        const Quat q = p.rotation();
        EXPECT_LT(quatDistance(q, axisAngle(axis, kPi)), 1e-14);
        EXPECT_NEAR(rotationAngle(q), kPi, 1e-14);
    }
    // Exact half-turn about -Z: w == 0, the largest component (z) is made positive.
    Pose p;
    p.I = Vec3(-1, 0, 0);
    p.J = Vec3(0, -1, 0);
    const Quat q = p.rotation();
    EXPECT_EQ(q.w, 0.0);
    EXPECT_EQ(q.z, 1.0);
}

TEST(Pose, ComposeAndInverseAgreeWithPointMaps) {
    Random rng(25);
    for (int i = 0; i < 200; ++i) {
        const Pose a = rng.pose(), b = rng.pose();
        const Vec3 p = rng.vec(-5, 5);
        EXPECT_NEAR(glm::length((a * b).transformPoint(p) - a.transformPoint(b.transformPoint(p))),
                    0.0, 1e-12);
        EXPECT_NEAR(glm::length(a.inverse().transformPoint(a.transformPoint(p)) - p), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(a.inverseTransformPoint(a.transformPoint(p)) - p), 0.0, 1e-12);
        EXPECT_LT(poseDistance(a * a.inverse(), Pose::identity(), 10.0), 1e-14);
        EXPECT_TRUE((a * b).isValid(1e-13));
    }
}

TEST(Pose, LocalRotationsTurnAboutTheFramesOwnAxes) {
    Random rng(26);
    for (int i = 0; i < 100; ++i) {
        const Pose p = rng.pose();
        const double a = rng.uniform(-3, 3);
        const Vec3 axes[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
        for (int axis = 0; axis < 3; ++axis) {
            Pose r = p;
            if (axis == 0) r.Rx(a);
            if (axis == 1) r.Ry(a);
            if (axis == 2) r.Rz(a);
            // Rotating about a local axis = composing with that rotation on the right.
            const Pose expected = p * Pose::fromPositionRotation(Vec3(0), axisAngle(axes[axis], a));
            EXPECT_LT(poseDistance(r, expected), 1e-14);
            EXPECT_EQ(r.O, p.O);
            EXPECT_NEAR(glm::length(r.transformVector(axes[axis]) - p.transformVector(axes[axis])),
                        0.0, 1e-15);
        }
    }
}

TEST(Pose, IsValidRejectsNonRigidFrames) {
    Pose nan;
    nan.O.x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(nan.isValid());
    Pose inf;
    inf.I.y = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(inf.isValid());
    Pose leftHanded;
    leftHanded.K = Vec3(0, 0, -1);
    EXPECT_FALSE(leftHanded.isValid());
    Pose skew;
    skew.J = glm::normalize(Vec3(0.1, 1, 0));
    EXPECT_FALSE(skew.isValid());
    Pose scaled;
    scaled.I = Vec3(2, 0, 0);
    EXPECT_FALSE(scaled.isValid());
}
