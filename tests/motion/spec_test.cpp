// MotionSpec's rules (motion/spec.h): validate() names the field and what was expected, and the
// names of the enums read back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "motion/spec.h"

namespace motionlab {
namespace {

MotionSpec twoPoses() {
    MotionSpec spec;
    spec.keyPoses = {KeyPose{Vec3(0.0), Quat(1.0, 0.0, 0.0, 0.0)},
                     KeyPose{Vec3(1.0, 2.0, 3.0), Quat(0.0, 0.0, 1.0, 0.0)}};
    return spec;
}

void expectError(const MotionSpec& spec, const std::string& field, const std::string& part) {
    const std::optional<FieldError> error = validate(spec);
    ASSERT_TRUE(error.has_value()) << "expected an error at " << field;
    EXPECT_EQ(error->field, field);
    EXPECT_NE(error->message.find(part), std::string::npos) << error->message;
}

TEST(MotionSpec, TwoUnitKeyPosesAndTheDefaultSettingsAreValid) {
    EXPECT_FALSE(validate(twoPoses()).has_value());
    MotionSpec spec = twoPoses();
    spec.closed = true;
    spec.interpolation = Interpolation::Decoupled;
    spec.subdivision = SubdivisionSettings{Scheme::JSpline, kMaxLevels, kMaxJSplineS};
    EXPECT_FALSE(validate(spec).has_value());
    spec.subdivision = SubdivisionSettings{Scheme::BSpline, 0, kMinJSplineS};
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(MotionSpec, FewerThanTwoKeyPosesAreAnError) {
    MotionSpec spec = twoPoses();
    spec.keyPoses.pop_back();
    expectError(spec, "keyposes", "expected at least 2 key poses, found 1");
    spec.keyPoses.clear();
    expectError(spec, "keyposes", "found 0");
}

TEST(MotionSpec, APositionOutsideTheCoordinateBoundNamesItsComponentAndTheBound) {
    EXPECT_EQ(kMaxCoordinate, 1e6);
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), 1e308, -1e308,
          std::nextafter(kMaxCoordinate, 2e6), -std::nextafter(kMaxCoordinate, 2e6)}) {
        MotionSpec spec = twoPoses();
        spec.keyPoses[1].position.z = bad;
        expectError(spec, "keyposes[1].position[2]", "expected a number from -1e+06 to 1e+06");
    }
    MotionSpec spec = twoPoses();
    spec.keyPoses[1].position.x = 1e308;
    const std::optional<FieldError> error = validate(spec);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->toString(),
              "keyposes[1].position[0]: expected a number from -1e+06 to 1e+06, found 1e+308");
    spec.keyPoses[1].position.x = std::nan("");
    expectError(spec, "keyposes[1].position[0]", "found nan");
}

TEST(MotionSpec, PositionsOnTheCoordinateBoundAreValid) {
    MotionSpec spec = twoPoses();
    spec.keyPoses[0].position = Vec3(kMaxCoordinate, -kMaxCoordinate, kMaxCoordinate);
    spec.keyPoses[1].position = Vec3(-kMaxCoordinate, kMaxCoordinate, -kMaxCoordinate);
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(MotionSpec, RotationsMustBeUnitAndNotZero) {
    MotionSpec spec = twoPoses();
    spec.keyPoses[0].rotation = Quat(0.0, 0.0, 0.0, 0.0);
    expectError(spec, "keyposes[0].rotation", "must not be the zero quaternion");
    spec.keyPoses[0].rotation = Quat(2.0, 0.0, 0.0, 0.0);
    expectError(spec, "keyposes[0].rotation", "expected a unit quaternion");
    spec.keyPoses[0].rotation = Quat(std::nan(""), 0.0, 0.0, 0.0);
    expectError(spec, "keyposes[0].rotation", "expected a unit quaternion");
    // Within the tolerance the rotation is kept as it is: valid.
    spec.keyPoses[0].rotation = Quat(1.0 + 0.5 * kUnitQuaternionTolerance, 0.0, 0.0, 0.0);
    EXPECT_FALSE(validate(spec).has_value());
}

TEST(MotionSpec, SettingsOutsideTheirRangesAreErrors) {
    MotionSpec spec = twoPoses();
    spec.subdivision.levels = kMaxLevels + 1;
    expectError(spec, "levels", "expected an integer from 0 to 8, found 9");
    spec.subdivision.levels = -1;
    expectError(spec, "levels", "found -1");
    spec = twoPoses();
    spec.subdivision.s = kMaxJSplineS + 0.5;
    expectError(spec, "s", "expected a number from -1.5 to 4, found 4.5");
    spec.subdivision.s = std::nan("");
    expectError(spec, "s", "found nan");
    spec = twoPoses();
    spec.interpolation = static_cast<Interpolation>(7);
    expectError(spec, "interpolation", "unknown interpolation");
    spec = twoPoses();
    spec.subdivision.scheme = static_cast<Scheme>(9);
    expectError(spec, "scheme", "unknown scheme");
}

TEST(MotionSpec, TheFirstProblemIsReported) {
    MotionSpec spec = twoPoses();
    spec.keyPoses[0].rotation = Quat(0.0, 0.0, 0.0, 0.0);
    spec.keyPoses[1].position.x = std::nan("");
    spec.subdivision.levels = 99;
    expectError(spec, "keyposes[0].rotation", "zero quaternion");
}

TEST(MotionSpec, NamesRoundTrip) {
    for (const Scheme scheme : kSchemes) {
        ASSERT_FALSE(schemeName(scheme).empty());
        EXPECT_EQ(schemeFromName(schemeName(scheme)), scheme);
    }
    for (const Interpolation interpolation : kInterpolations)
        EXPECT_EQ(interpolationFromName(interpolationName(interpolation)), interpolation);
    EXPECT_EQ(interpolationName(Interpolation::Screw), "screw");
    EXPECT_EQ(interpolationName(Interpolation::Decoupled), "decoupled");
    EXPECT_FALSE(interpolationFromName("Screw").has_value());
    EXPECT_FALSE(schemeFromName("").has_value());
}

}  // namespace
}  // namespace motionlab
