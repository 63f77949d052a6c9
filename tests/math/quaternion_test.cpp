// Quaternions: slerp against the closed-form rotation, its short arc and its stability, and Euler
// angles both ways.
#include <gtest/gtest.h>

#include <cmath>

#include "math/quaternion.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::axisAngle;
using motionlab::test::quatDistance;
using motionlab::test::Random;
using motionlab::test::rotationAngle;

TEST(Slerp, FollowsTheClosedFormRotation) {
    Random rng(27);
    for (int i = 0; i < 200; ++i) {
        const Quat q0 = rng.quat();
        const Vec3 axis = rng.unitVec();
        const double angle = rng.uniform(-3.1, 3.1);
        const Quat q1 = axisAngle(axis, angle) * q0;  // q0 then a turn about axis
        for (double u : {-0.5, 0.0, 0.25, 0.5, 1.0, 1.125}) {
            const Quat expected = axisAngle(axis, u * angle) * q0;
            EXPECT_LT(quatDistance(slerp(q0, q1, u), expected), 1e-14) << angle << " " << u;
        }
    }
}

TEST(Slerp, TakesTheShortArcForEitherSign) {
    Random rng(28);
    for (int i = 0; i < 100; ++i) {
        const Quat q0 = rng.quat(), q1 = rng.quat();
        const Quat minus(-q1.w, -q1.x, -q1.y, -q1.z);
        for (double u : {0.3, 0.8}) {
            EXPECT_LT(quatDistance(slerp(q0, q1, u), slerp(q0, minus, u)), 1e-14);
            // The short arc turns by at most u times the rotation angle between them.
            const Quat rel = glm::conjugate(q0) * slerp(q0, q1, u);
            EXPECT_LE(rotationAngle(rel), u * rotationAngle(glm::conjugate(q0) * q1) + 1e-12);
        }
    }
}

TEST(Slerp, IsStableForNearlyEqualAndIdenticalQuaternions) {
    const Quat q0 = axisAngle(Vec3(1, -2, 0.5), 2.0);
    EXPECT_LT(quatDistance(slerp(q0, q0, 0.37), q0), 1e-16);
    for (double gap : {1e-6, 1e-9, 1e-12, 1e-15}) {
        const Quat q1 = axisAngle(Vec3(0, 0, 1), gap) * q0;
        const Quat mid = slerp(q0, q1, 0.5);
        EXPECT_TRUE(isUnit(mid, 1e-15));
        EXPECT_LT(quatDistance(mid, axisAngle(Vec3(0, 0, 1), gap / 2) * q0), 1e-16 * 4);
    }
    // q and -q are the same rotation: slerp stays at q.
    const Quat minus(-q0.w, -q0.x, -q0.y, -q0.z);
    EXPECT_LT(quatDistance(slerp(q0, minus, 0.5), q0), 1e-16);
}

TEST(Euler, RoundTripsThroughTheQuaternion) {
    Random rng(31);
    for (int i = 0; i < 500; ++i) {
        const Vec3 e(rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1));
        const Quat q = quatFromEuler(e);
        EXPECT_NEAR(glm::length(eulerFromQuat(q) - e), 0.0, 1e-12);
        // And the convention: about world X, then world Y, then world Z.
        const Vec3 v = rng.vec(-1, 1);
        const auto turn = [](const Vec3& axis, double a, const Vec3& p) {
            return rotate(axisAngle(axis, a), p);
        };
        const Vec3 expected =
            turn(Vec3(0, 0, 1), e.z, turn(Vec3(0, 1, 0), e.y, turn(Vec3(1, 0, 0), e.x, v)));
        EXPECT_NEAR(glm::length(rotate(q, v) - expected), 0.0, 1e-14);
    }
    for (const Quat& q : {Random(32).quat(), Random(33).quat()}) {
        EXPECT_LT(std::abs(std::abs(glm::dot(quatFromEuler(eulerFromQuat(q)), q)) - 1.0), 1e-14);
    }
}

TEST(Euler, GimbalLockKeepsTheRotation) {
    for (double y : {0.5 * kPi, -0.5 * kPi}) {
        const Quat q = quatFromEuler(Vec3(0.4, y, -0.3));
        const Vec3 e = eulerFromQuat(q);
        EXPECT_EQ(e.x, 0.0);
        EXPECT_NEAR(e.y, y, 1e-15);
        EXPECT_LT(std::abs(std::abs(glm::dot(quatFromEuler(e), q)) - 1.0), 1e-12);
    }
}
