// The "motion" section of a preset (preset/motion_section.cpp): key poses, closed and the
// interpolation, every error with its JSON path, rotations normalised with a warning, and the
// subdivision settings (scheme, levels, s).
// [SECTION] Valid sections
// [SECTION] Bad input
// [SECTION] Warnings
// [SECTION] Subdivision settings
// [SECTION] Key pose times
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

#include "math/quaternion.h"
#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] Valid sections

TEST(PresetParse, ReadsClosedAndDecoupled) {
    const PresetLoadResult r = parse(withKeyPoses(
        R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
            {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])",
        R"(, "closed": true, "interpolation": "decoupled")"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.preset->motion.closed);
    EXPECT_EQ(r.preset->motion.interpolation, Interpolation::Decoupled);
}

TEST(PresetParse, NearlyUnitQuaternionIsKeptBitExactWithoutWarning) {
    // Norm 1 + 5e-10: within the 1e-9 tolerance, so the numbers are kept as written.
    const PresetLoadResult r = parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 0, 1.0000000005]"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.preset->motion.keyPoses[0].rotation.w, 1.0000000005);
}

TEST(PresetParse, KeepsTheSignOfTheQuaternionAsWritten) {
    const PresetLoadResult r = parse(withFirstKeyPose("[0, 0, 0]", "[0, -0.6, 0, -0.8]"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->motion.keyPoses[0].rotation.y, -0.6);
    EXPECT_EQ(r.preset->motion.keyPoses[0].rotation.w, -0.8);
}

// [SECTION] Bad input

TEST(PresetParse, MissingKeyPosesIsAnError) {
    expectError(parse(R"({"format": "motionlab-preset", "version": 1, "motion": {}})"),
                "motion.keyposes", {"missing field", "expected an array of at least 2 key poses"});
}

TEST(PresetParse, FewerThanTwoKeyPosesIsAnError) {
    expectError(parse(withKeyPoses("[]")), "motion.keyposes",
                {"expected at least 2 key poses", "found 0"});
    expectError(parse(withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]}])")),
                "motion.keyposes", {"expected at least 2 key poses", "found 1"});
}

TEST(PresetParse, MissingPositionOrRotationIsAnError) {
    expectError(parse(withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                       {"rotation": [0, 0, 0, 1]}])")),
                "motion.keyposes[1].position",
                {"missing field", "expected an array of 3 numbers [x, y, z]"});
    expectError(parse(withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                       {"position": [0, 0, 0]}])")),
                "motion.keyposes[1].rotation",
                {"missing field", "expected a unit quaternion [x, y, z, w]"});
}

TEST(PresetParse, WronglyTypedFieldsNameExpectedAndFoundTypes) {
    struct Case {
        std::string text, path, expected, found;
    };
    const std::string twoPoses = R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                     {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])";
    const Case cases[] = {
        {withKeyPoses("{}"), "motion.keyposes", "expected an array", "found an object"},
        {withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]}, 5])"),
         "motion.keyposes[1]", "expected an object", "found the number 5"},
        {withFirstKeyPose(R"("0 0 0")", "[0, 0, 0, 1]"), "motion.keyposes[0].position",
         "expected an array of 3 numbers [x, y, z]", "found the string \"0 0 0\""},
        {withFirstKeyPose("[0, null, 0]", "[0, 0, 0, 1]"), "motion.keyposes[0].position[1]",
         "expected a number", "found null"},
        {withFirstKeyPose("[0, 0, 0]", "[0, 0, true, 1]"), "motion.keyposes[0].rotation[2]",
         "expected a number", "found the boolean true"},
        {withFirstKeyPose("[0, 0, [0]]", "[0, 0, 0, 1]"), "motion.keyposes[0].position[2]",
         "expected a number", "found an array of 1 element"},
        {withKeyPoses(twoPoses, R"(, "closed": "yes")"), "motion.closed",
         "expected a boolean (true or false)", "found the string \"yes\""},
        {withKeyPoses(twoPoses, R"(, "interpolation": 1)"), "motion.interpolation",
         "expected a string", "found the number 1"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path);
        expectError(parse(c.text), c.path, {c.expected, c.found});
    }
}

TEST(PresetParse, WrongArrayLengthsAreErrors) {
    expectError(parse(withFirstKeyPose("[0, 0]", "[0, 0, 0, 1]")), "motion.keyposes[0].position",
                {"expected an array of 3 numbers [x, y, z]", "found an array of 2 elements"});
    expectError(parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 1]")), "motion.keyposes[0].rotation",
                {"expected an array of 4 numbers [x, y, z, w]", "found an array of 3 elements"});
    expectError(parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 0, 1, 0]")),
                "motion.keyposes[0].rotation", {"found an array of 5 elements"});
}

TEST(PresetParse, APositionOutsideTheCoordinateBoundIsAnErrorThatGivesTheBound) {
    EXPECT_EQ(parse(withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                     {"position": [1e308, 0, 0], "rotation": [0, 0, 0, 1]}])"))
                  .error->toString(),
              "test.json: motion.keyposes[1].position[0]: expected a number from -1e+06 to "
              "1e+06, found 1e+308");
    expectError(parse(withFirstKeyPose("[0, -1000000.0000000001, 0]", "[0, 0, 0, 1]")),
                "motion.keyposes[0].position[1]", {"found -1000000.0000000001"});
    // The bound itself is valid, and kept exactly.
    const PresetLoadResult r = parse(withFirstKeyPose("[1e6, -1e6, 1000000]", "[0, 0, 0, 1]"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->motion.keyPoses[0].position, Vec3(1e6, -1e6, 1e6));
}

TEST(PresetParse, UnknownInterpolationIsAnError) {
    const std::string twoPoses = R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                     {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])";
    expectError(parse(withKeyPoses(twoPoses, R"(, "interpolation": "Screw")")),
                "motion.interpolation", {"expected \"screw\" or \"decoupled\"", "found \"Screw\""});
}

TEST(PresetParse, ZeroQuaternionIsAnError) {
    expectError(parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 0, 0]")), "motion.keyposes[0].rotation",
                {"must not be the zero quaternion", "expected a unit quaternion"});
    expectError(parse(withFirstKeyPose("[0, 0, 0]", "[-0.0, 0, 0, -0.0]")),
                "motion.keyposes[0].rotation", {"zero quaternion"});
}

// [SECTION] Warnings

TEST(PresetParse, NonUnitQuaternionIsNormalizedWithAWarning) {
    const PresetLoadResult r = parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 3, 4]"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    const PresetDiagnostic& w = r.warnings[0];
    EXPECT_EQ(w.file, kLabel);
    EXPECT_EQ(w.path, "motion.keyposes[0].rotation");
    EXPECT_EQ(w.message, "not a unit quaternion (norm 5); normalised to [0, 0, 0.6, 0.8]");
    const Quat& q = r.preset->motion.keyPoses[0].rotation;
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.0);
    EXPECT_EQ(q.z, 0.6);
    EXPECT_EQ(q.w, 0.8);
}

TEST(PresetParse, QuaternionWhoseNormExceedsTheLargestDoubleWarnsWithItsNorm) {
    // The norm, 3.4e308, is beyond the largest double (1.797e308); the warning still gives it.
    const PresetLoadResult r =
        parse(withFirstKeyPose("[0, 0, 0]", "[1.7e308, 1.7e308, 1.7e308, 1.7e308]"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].message,
              "not a unit quaternion (norm 3.4e+308); normalised to [0.5, 0.5, 0.5, 0.5]");
    const Quat& q = r.preset->motion.keyPoses[0].rotation;
    EXPECT_EQ(q.x, 0.5);
    EXPECT_EQ(q.y, 0.5);
    EXPECT_EQ(q.z, 0.5);
    EXPECT_EQ(q.w, 0.5);
    const PresetLoadResult largest =
        parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 0, -1.7976931348623157e308]"));
    ASSERT_TRUE(largest.ok()) << largest.error->toString();
    ASSERT_EQ(largest.warnings.size(), 1u);
    EXPECT_TRUE(contains(largest.warnings[0].message, "(norm 1.7976931348623157e+308)"))
        << largest.warnings[0].message;
}

TEST(PresetParse, TinyAndHugeQuaternionsNormalizeWithoutUnderOrOverflow) {
    const PresetLoadResult tiny = parse(withFirstKeyPose("[0, 0, 0]", "[0, 3e-200, 0, 4e-200]"));
    ASSERT_TRUE(tiny.ok()) << tiny.error->toString();
    EXPECT_NEAR(tiny.preset->motion.keyPoses[0].rotation.y, 0.6, 1e-15);
    EXPECT_NEAR(tiny.preset->motion.keyPoses[0].rotation.w, 0.8, 1e-15);
    EXPECT_TRUE(isUnit(tiny.preset->motion.keyPoses[0].rotation, 1e-15));

    const PresetLoadResult huge = parse(withFirstKeyPose("[0, 0, 0]", "[1e300, 0, 0, 1e300]"));
    ASSERT_TRUE(huge.ok()) << huge.error->toString();
    EXPECT_NEAR(huge.preset->motion.keyPoses[0].rotation.x, std::sqrt(0.5), 1e-15);
    EXPECT_TRUE(isUnit(huge.preset->motion.keyPoses[0].rotation, 1e-15));
}

// [SECTION] Subdivision settings
// [SECTION] Key pose times

namespace {

// A valid two-pose preset with the given extra fields of the motion section.
std::string withMotionFields(const std::string& fields) {
    return withKeyPoses(R"([{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                            {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])",
                        ", " + fields);
}

}  // namespace

TEST(PresetSubdivision, ReadsEverySchemeByItsName) {
    const std::pair<const char*, Scheme> names[] = {{"polyscrew", Scheme::Polyscrew},
                                                    {"fourpoint", Scheme::FourPoint},
                                                    {"jarek", Scheme::Jarek},
                                                    {"bspline", Scheme::BSpline},
                                                    {"jspline", Scheme::JSpline}};
    for (const auto& [name, scheme] : names) {
        const PresetLoadResult r =
            parse(withMotionFields(R"("scheme": ")" + std::string(name) + R"(", "levels": 3)"));
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_TRUE(r.warnings.empty()) << name;
        EXPECT_EQ(r.preset->motion.subdivision.scheme, scheme) << name;
        EXPECT_EQ(r.preset->motion.subdivision.levels, 3) << name;
        EXPECT_EQ(r.preset->motion.subdivision.s, 0.5) << name;  // the default
    }
}

TEST(PresetSubdivision, ReadsLevelsFromZeroToEight) {
    for (int levels = 0; levels <= kMaxLevels; ++levels) {
        const PresetLoadResult r =
            parse(withMotionFields(R"("scheme": "bspline", "levels": )" + std::to_string(levels)));
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_TRUE(r.warnings.empty());
        EXPECT_EQ(r.preset->motion.subdivision.levels, levels);
    }
}

TEST(PresetSubdivision, ReadsSForJSplineAcrossItsRange) {
    for (const char* text : {"-1.5", "-0.25", "0", "1.5", "4", "4.0", "3.9999999999999996"}) {
        const PresetLoadResult r =
            parse(withMotionFields(R"("scheme": "jspline", "s": )" + std::string(text)));
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_TRUE(r.warnings.empty()) << text;
        EXPECT_EQ(r.preset->motion.subdivision.scheme, Scheme::JSpline);
        EXPECT_EQ(r.preset->motion.subdivision.s, std::strtod(text, nullptr)) << text;
    }
}

TEST(PresetSubdivision, UnknownSchemeIsAnErrorThatListsTheValidNames) {
    const std::string names =
        R"(expected one of "polyscrew", "fourpoint", "jarek", "bspline", "jspline")";
    const PresetLoadResult r = parse(withMotionFields(R"("scheme": "four-point")"));
    expectError(r, "motion.scheme", {names, R"(found "four-point")"});
    EXPECT_EQ(r.error->toString(),
              std::string("test.json: motion.scheme: ") + names + R"(, found "four-point")");
    // Names are case-sensitive.
    expectError(parse(withMotionFields(R"("scheme": "BSpline")")), "motion.scheme",
                {names, R"(found "BSpline")"});
    expectError(parse(withMotionFields(R"("scheme": 1)")), "motion.scheme",
                {"expected a string", "found the number 1"});
}

TEST(PresetSubdivision, LevelsOutsideZeroToEightOrNotAWholeNumberIsAnError) {
    const std::pair<const char*, const char*> cases[] = {
        {"9", "found the number 9"},
        {"-1", "found the number -1"},
        {"2.5", "found the number 2.5"},
        {"4.0", "found the number 4.0"},
        {"\"4\"", "found the string \"4\""},
        {"true", "found the boolean true"},
        {"null", "found null"},
        {"18446744073709551615", "found the number 18446744073709551615"},
        {"-9223372036854775808", "found the number -9223372036854775808"},
    };
    for (const auto& [text, found] : cases) {
        SCOPED_TRACE(text);
        expectError(parse(withMotionFields(R"("scheme": "jarek", "levels": )" + std::string(text))),
                    "motion.levels", {"expected an integer from 0 to 8", found});
    }
    EXPECT_EQ(parse(withMotionFields(R"("levels": 9)")).error->toString(),
              "test.json: motion.levels: expected an integer from 0 to 8, found the number 9");
}

TEST(PresetSubdivision, SOutsideItsRangeIsAnErrorThatGivesTheRange) {
    const std::pair<const char*, const char*> cases[] = {
        {"4.5", "found the number 4.5"},
        {"-1.6", "found the number -1.6"},
        {"4.000000000000001", "found the number 4.000000000000001"},
        {"1e300", "found the number 1e+300"},
        {"\"0.5\"", "found the string \"0.5\""},
        {"null", "found null"},
        {"[1]", "found an array of 1 element"},
    };
    for (const auto& [text, found] : cases) {
        SCOPED_TRACE(text);
        expectError(parse(withMotionFields(R"("scheme": "jspline", "s": )" + std::string(text))),
                    "motion.s", {"expected a number from -1.5 to 4", found});
    }
    EXPECT_EQ(parse(withMotionFields(R"("scheme": "jspline", "s": 5)")).error->toString(),
              "test.json: motion.s: expected a number from -1.5 to 4, found the number 5");
    // The range holds whatever the scheme: a kept value must be usable by "jspline".
    expectError(parse(withMotionFields(R"("scheme": "bspline", "s": -2)")), "motion.s",
                {"expected a number from -1.5 to 4", "found the number -2"});
    // A number too large for a double fails while parsing, still naming the field.
    expectError(parse(withMotionFields(R"("scheme": "jspline", "s": 1e999)")), "motion.s",
                {"must be a finite number", "1e999"});
}

TEST(PresetSubdivision, SWithAnotherSchemeIsKeptWithAWarning) {
    const PresetLoadResult r = parse(withMotionFields(R"("scheme": "bspline", "s": 1.5)"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->motion.subdivision.scheme, Scheme::BSpline);
    EXPECT_EQ(r.preset->motion.subdivision.s, 1.5);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].file, kLabel);
    EXPECT_EQ(r.warnings[0].path, "motion.s");
    EXPECT_EQ(r.warnings[0].message,
              R"(used only by the scheme "jspline"; "bspline" ignores it (the value is kept))");
    // Without a scheme the default, "polyscrew", is named.
    const PresetLoadResult noScheme = parse(withMotionFields(R"("s": 2)"));
    ASSERT_TRUE(noScheme.ok()) << noScheme.error->toString();
    ASSERT_EQ(noScheme.warnings.size(), 1u);
    EXPECT_EQ(noScheme.warnings[0].message,
              R"(used only by the scheme "jspline"; "polyscrew" ignores it (the value is kept))");
    // The kept value is saved, so load -> save -> load gives it back (with the same warning).
    const PresetLoadResult again = parse(serializePreset(*r.preset));
    ASSERT_TRUE(again.ok()) << again.error->toString();
    expectBitExact(*r.preset, *again.preset);
    EXPECT_EQ(again.warnings.size(), 1u);
}

TEST(PresetSubdivision, SchemeAfterSIsStillKnownWhenSIsRead) {
    // Fields are read by name, not in file order: s before scheme is judged by the scheme.
    const PresetLoadResult r = parse(withMotionFields(R"("s": 1.5, "scheme": "jspline")"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.preset->motion.subdivision.s, 1.5);
}

// [SECTION] Key pose times

namespace {

std::string timedKeyPoses(const std::string& t0, const std::string& t1, const std::string& t2) {
    // Built by appending: GCC 12 warns falsely (-Wstringop-overflow) on chains of +.
    const auto key = [](const char* x, const std::string& time) {
        std::string text = R"({"position": [)";
        text += x;
        text += R"(, 0, 0], "rotation": [0, 0, 0, 1])";
        if (!time.empty()) {
            text += R"(, "time": )";
            text += time;
        }
        text += '}';
        return text;
    };
    std::string keys = "[";
    keys += key("0", t0);
    keys += ", ";
    keys += key("1", t1);
    keys += ", ";
    keys += key("2", t2);
    keys += ']';
    return withKeyPoses(keys);
}

}  // namespace

TEST(PresetTimes, ReadsTheTimeOfEveryKeyPose) {
    const PresetLoadResult r = parse(timedKeyPoses("0", "0.25", "3.5"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    const auto& keys = r.preset->motion.keyPoses;
    EXPECT_EQ(keys[0].time, 0.0);
    EXPECT_EQ(keys[1].time, 0.25);
    EXPECT_EQ(keys[2].time, 3.5);
    const PresetLoadResult none = parse(timedKeyPoses("", "", ""));
    ASSERT_TRUE(none.ok()) << none.error->toString();
    for (const KeyPose& key : none.preset->motion.keyPoses)
        EXPECT_FALSE(key.time);
}

TEST(PresetTimes, TimesThatDoNotStrictlyIncreaseAreAnErrorAtTheirField) {
    expectError(parse(timedKeyPoses("0", "1", "1")), "motion.keyposes[2].time",
                {"expected a time greater than keyposes[1].time (1)", "found 1"});
    expectError(parse(timedKeyPoses("0", "2", "1.5")), "motion.keyposes[2].time",
                {"greater than keyposes[1].time (2)", "found 1.5"});
}

TEST(PresetTimes, SomeKeyPosesWithoutATimeIsAnError) {
    expectError(parse(timedKeyPoses("0", "", "1")), "motion.keyposes[1].time",
                {"missing", "either every key pose has a time or none has"});
    expectError(parse(timedKeyPoses("", "1", "")), "motion.keyposes[1].time",
                {"unexpected", "either every key pose has a time or none has"});
}

TEST(PresetTimes, NegativeHugeOrNonNumericTimesAreErrors) {
    expectError(parse(timedKeyPoses("-1", "1", "2")), "motion.keyposes[0].time", {"-1"});
    expectError(parse(timedKeyPoses("0", "1", "2e7")), "motion.keyposes[2].time",
                {"from 0 to 1e+06", "20000000.0"});
    expectError(parse(timedKeyPoses("0", "\"1\"", "2")), "motion.keyposes[1].time",
                {"expected a number"});
}

TEST(PresetTimes, RoundTripIsBitExactAndPresetsWithoutTimesWriteNone) {
    Preset preset;
    preset.motion.keyPoses = {KeyPose{Vec3(0, 0, 0), Quat(1, 0, 0, 0), 0.1},
                              KeyPose{Vec3(1, 0, 0), Quat(1, 0, 0, 0), 1.0 / 3.0},
                              KeyPose{Vec3(2, 0, 0), Quat(1, 0, 0, 0), 5e-324 + 1e5}};
    const std::string text = serializePreset(preset);
    EXPECT_TRUE(contains(text, "\"rotation\": [0.0, 0.0, 0.0, 1.0],\n        \"time\": 0.1\n"))
        << text;
    const PresetLoadResult r = parse(text);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    expectBitExact(preset, *r.preset);
    EXPECT_EQ(serializePreset(*r.preset), text);
    for (KeyPose& key : preset.motion.keyPoses)
        key.time.reset();
    EXPECT_FALSE(contains(serializePreset(preset), "time"));
}
