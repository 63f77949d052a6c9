// Poses and quaternions: frames, composition, local rotations, conversions and slerp, each
// checked against a closed form or a second formulation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "math/pose.h"
#include "math/quaternion.h"
#include "motion/decoupled.h"
#include "motion/screw.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::axisAngle;
using motionlab::test::Random;

namespace {

// Rodrigues' formula, written independently of quaternions.
Vec3 rodrigues(const Vec3& axis, double angle, const Vec3& v) {
    const Vec3 k = glm::normalize(axis);
    return v * std::cos(angle) + glm::cross(k, v) * std::sin(angle) +
           k * glm::dot(k, v) * (1 - std::cos(angle));
}

double quatDistance(const Quat& a, const Quat& b) {
    // Same rotation up to sign.
    const double plus =
        std::abs(a.w - b.w) + std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
    const double minus =
        std::abs(a.w + b.w) + std::abs(a.x + b.x) + std::abs(a.y + b.y) + std::abs(a.z + b.z);
    return std::min(plus, minus);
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

TEST(Pose, FromDirectionUpBuildsTheLectureFrame) {
    const Pose p = Pose::fromDirectionUp(Vec3(1, 2, 3), Vec3(0, 0, 2), Vec3(0, 1, 0));
    EXPECT_TRUE(p.isValid(1e-15));
    EXPECT_EQ(p.O, Vec3(1, 2, 3));
    EXPECT_EQ(p.K, Vec3(0, 0, 1));
    EXPECT_EQ(p.I, Vec3(1, 0, 0));  // up x K
    EXPECT_EQ(p.J, Vec3(0, 1, 0));
    Random rng(24);
    for (int i = 0; i < 100; ++i) {
        const Vec3 dir = rng.vec(-3, 3), up = rng.vec(-3, 3);
        const Pose q = Pose::fromDirectionUp(Vec3(0), dir, up);
        EXPECT_TRUE(q.isValid(1e-14));
        EXPECT_NEAR(glm::length(q.K - glm::normalize(dir)), 0.0, 1e-15);
        EXPECT_NEAR(glm::dot(q.I, up), 0.0, 1e-13);  // I is perpendicular to up
        EXPECT_GT(glm::dot(q.J, up), 0.0);           // J leans towards up
    }
}

TEST(Pose, FromDirectionUpFallsBackWhenUpIsParallelOrZero) {
    for (const Vec3& dir : {Vec3(0, 1, 0), Vec3(0, 0, -3), Vec3(1e-3, 1, 0)}) {
        for (const Vec3& up : {dir, -2.0 * dir, Vec3(0)}) {
            const Pose p = Pose::fromDirectionUp(Vec3(0), dir, up);
            EXPECT_TRUE(p.isValid(1e-14)) << dir.x << " " << dir.y << " " << dir.z;
            EXPECT_NEAR(glm::length(p.K - glm::normalize(dir)), 0.0, 1e-15);
        }
    }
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

TEST(Pose, OrthonormalizeRepairsDriftAndKeepsK) {
    Pose p = Pose::fromPositionRotation(Vec3(1, 2, 3), axisAngle(Vec3(1, 1, 0), 0.7));
    const Vec3 k = p.K;
    p.I *= 1.001;
    p.J += Vec3(1e-4, -2e-4, 3e-5);
    p.K *= 0.999;
    EXPECT_FALSE(p.isValid());
    p.orthonormalize();
    EXPECT_TRUE(p.isValid(1e-15));
    EXPECT_NEAR(glm::length(p.K - k), 0.0, 1e-15);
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

// [SECTION] Slerp and decoupled interpolation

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

TEST(Decoupled, MovesTheOriginOnAStraightLineAndSlerpsTheFrame) {
    Random rng(29);
    for (int i = 0; i < 100; ++i) {
        const Pose a = rng.pose(), b = rng.pose();
        EXPECT_LT(poseDistance(interpolateDecoupled(a, b, 0.0), a), 1e-15 * 16);
        EXPECT_LT(poseDistance(interpolateDecoupled(a, b, 1.0), b, 10.0), 1e-14);
        const double t = rng.uniform(-0.5, 1.5);
        const Pose m = interpolateDecoupled(a, b, t);
        EXPECT_LT(glm::length(m.O - (a.O + t * (b.O - a.O))), 1e-13);
        EXPECT_LT(quatDistance(m.rotation(), slerp(a.rotation(), b.rotation(), t)), 1e-14);
        const DecoupledSegment seg = makeDecoupledSegment(a, b);
        EXPECT_LT(poseDistance(seg.evaluate(t), m), 1e-15);
    }
}

TEST(Decoupled, DependsOnTheObjectFrameWhereTheScrewDoesNot) {
    Random rng(30);
    const Pose a = rng.pose(), b = rng.pose();
    Pose g = rng.pose();
    g.O = Vec3(3, 0, 0);  // an object frame away from the body's origin
    const Pose viaFrame = interpolateDecoupled(a * g, b * g, 0.5) * g.inverse();
    EXPECT_GT(poseDistance(viaFrame, interpolateDecoupled(a, b, 0.5)), 1e-3);
    const Screw s = makeScrew(a, b), sg = makeScrew(a * g, b * g);
    EXPECT_LT(poseDistance(sg.evaluate(0.5) * g.inverse(), s.evaluate(0.5), 10.0), 1e-13);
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
