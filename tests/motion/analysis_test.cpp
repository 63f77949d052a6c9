// Motion analysis: derivatives against finite differences, path length and total rotation
// against dense sampling, and the speed profile.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "motion/analysis.h"
#include "motion/motion.h"
#include "motion/polyscrew.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::Random;
using motionlab::test::rotationAngle;

TEST(Analysis, DerivativesMatchFiniteDifferences) {
    Random rng(60);
    std::vector<Pose> keys;
    for (int i = 0; i < 5; ++i)
        keys.push_back(rng.pose(4));
    for (Interpolation mode : {Interpolation::Screw, Interpolation::Decoupled}) {
        const Polyscrew path(keys, false, mode);
        const double h = 1e-5;
        for (int k = 0; k < 4; ++k) {
            for (double t : {0.2, 0.5, 0.8}) {
                const double u = (k + t) / 4.0;
                const MotionDerivatives d = segmentDerivatives(path, k, t);
                const Pose minus = path.evaluate(u - h), here = path.evaluate(u),
                           plus = path.evaluate(u + h);
                const Vec3 velocity = (plus.O - minus.O) / (2 * h);
                const Vec3 acceleration = (plus.O - 2.0 * here.O + minus.O) / (h * h);
                EXPECT_NEAR(glm::length(d.velocity - velocity), 0.0,
                            1e-6 * (1 + glm::length(velocity)));
                EXPECT_NEAR(glm::length(d.acceleration - acceleration), 0.0,
                            1e-3 * (1 + glm::length(acceleration)));
                // Angular velocity: the relative rotation over a small step, as a rotation vector.
                const Pose rel = plus * minus.inverse();
                const Quat q = rel.rotation();
                const Vec3 rotationVector = 2.0 * Vec3(q.x, q.y, q.z) / (2 * h);
                EXPECT_NEAR(glm::length(d.angularVelocity - rotationVector), 0.0,
                            1e-6 * (1 + glm::length(rotationVector)));
            }
        }
    }
}

TEST(Analysis, PathLengthAndRotationAgreeWithDenseSampling) {
    Random rng(61);
    std::vector<Pose> keys;
    for (int i = 0; i < 4; ++i)
        keys.push_back(rng.pose(4));
    for (Interpolation mode : {Interpolation::Screw, Interpolation::Decoupled}) {
        const Polyscrew path(keys, true, mode);
        const MotionAnalysis a = analyzeMotion(path);
        double length = 0.0, rotation = 0.0;
        const int n = 200000;
        Pose previous = path.evaluate(0.0);
        for (int i = 1; i <= n; ++i) {
            const Pose p = path.evaluate(static_cast<double>(i) / n);
            length += glm::length(p.O - previous.O);
            rotation += rotationAngle((p * previous.inverse()).rotation());
            previous = p;
        }
        EXPECT_NEAR(a.pathLength, length, 1e-6 * length);
        EXPECT_NEAR(a.totalRotation, rotation, 1e-6 * rotation);
        EXPECT_EQ(a.segments, 4);
    }
}

TEST(Analysis, SpeedProfileSamplesTheExactSpeeds) {
    Random rng(62);
    std::vector<Pose> keys;
    for (int i = 0; i < 3; ++i)
        keys.push_back(rng.pose(4));
    const Polyscrew path(keys, false);
    std::vector<double> linear(5), angular(5);
    speedProfile(path, linear, angular);
    // u = 0, 0.25, 0.5 (the start of segment 1), 0.75, 1.
    EXPECT_DOUBLE_EQ(linear[0], glm::length(segmentDerivatives(path, 0, 0.0).velocity));
    EXPECT_DOUBLE_EQ(linear[2], glm::length(segmentDerivatives(path, 1, 0.0).velocity));
    EXPECT_DOUBLE_EQ(angular[3], 2.0 * path.screw(1).angle);
    // Screw speed is constant along each helix.
    EXPECT_NEAR(linear[1], linear[0], 1e-12 * linear[0]);
}

// Key poses on the corners of the coordinate bound (motion/spec.h), turned far from one another:
// at every scheme, 8 levels, open and closed, screw and decoupled, the path, its analysis, the
// speed profile and the key-pose screws stay finite (issue 10: 1e308 made the path inf).
TEST(Analysis, KeyPosesAtTheCoordinateBoundGiveFiniteFigures) {
    const double b = kMaxCoordinate;
    MotionSpec spec;
    const Vec3 corners[] = {Vec3(-b, -b, -b), Vec3(b, b, -b), Vec3(-b, b, b), Vec3(b, -b, b)};
    for (std::size_t i = 0; i < std::size(corners); ++i) {
        const double a = 2.5 * static_cast<double>(i);
        const Quat q = glm::normalize(Quat(std::cos(a), std::sin(a), 0.5, -0.25 * a));
        spec.keyPoses.push_back(KeyPose{corners[i], q});
    }
    ASSERT_FALSE(validate(spec).has_value());
    const auto finite = [](const Vec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    std::vector<double> linear(257), angular(257);
    for (const Scheme scheme : kSchemes) {
        for (const bool closed : {false, true}) {
            for (const Interpolation mode : {Interpolation::Screw, Interpolation::Decoupled}) {
                SCOPED_TRACE(std::string(schemeName(scheme)) + (closed ? " closed " : " open ") +
                             std::string(interpolationName(mode)));
                spec.closed = closed;
                spec.interpolation = mode;
                spec.subdivision = SubdivisionSettings{scheme, kMaxLevels, kMaxJSplineS};
                Motion motion;
                motion.update(spec);
                for (int i = 0; i <= 64; ++i) {
                    const Pose p = motion.evaluate(i / 64.0);
                    ASSERT_TRUE(finite(p.O) && finite(p.I) && finite(p.J) && finite(p.K));
                }
                const MotionAnalysis a = analyzeMotion(motion.path());
                for (const double figure : {a.pathLength, a.totalRotation, a.maxSpeed,
                                            a.maxAngularSpeed, a.maxLinearVelocityJump,
                                            a.maxAngularVelocityJump, a.maxLinearAccelerationJump})
                    EXPECT_TRUE(std::isfinite(figure)) << figure;
                EXPECT_GT(a.pathLength, 0.0);
                speedProfile(motion.path(), linear, angular);
                for (std::size_t i = 0; i < linear.size(); ++i)
                    ASSERT_TRUE(std::isfinite(linear[i]) && std::isfinite(angular[i])) << i;
                for (int k = 0; k < motion.path().segmentCount(); ++k) {
                    const Screw& s = motion.path().screw(k);
                    ASSERT_TRUE(finite(s.axisPoint) && finite(s.axisDirection) &&
                                std::isfinite(s.distance) && std::isfinite(s.angle));
                }
            }
        }
    }
}
