// The preset document (preset/preset.cpp): the documented example, the header (format, version,
// name), the rule that a preset holds a section, and serialisation with its round trips.
// [SECTION] Valid documents
// [SECTION] Bad input: header
// [SECTION] Serialisation and round trips
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>

#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] Valid documents

TEST(PresetParse, ReadsTheDocumentedExample) {
    const PresetLoadResult r = parse(R"({
      "format": "motionlab-preset",
      "version": 1,
      "name": "two poses",
      "motion": {
        "keyposes": [ { "position": [0, 0, 0], "rotation": [0, 0, 0, 1] },
                      { "position": [4, 1, 0],
                        "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476] } ],
        "closed": false,
        "interpolation": "screw",
        "scheme": "jarek",
        "levels": 4
      }
    })");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    const Preset& p = *r.preset;
    EXPECT_EQ(p.name, "two poses");
    EXPECT_FALSE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(p.motion.subdivision, (SubdivisionSettings{Scheme::Jarek, 4, 0.5}));
    ASSERT_EQ(p.motion.keyPoses.size(), 2u);
    EXPECT_EQ(p.motion.keyPoses[1].position, Vec3(4, 1, 0));
    // glTF order [x, y, z, w] in the file; GLM's Quat(w, x, y, z) in memory.
    const Quat& q = p.motion.keyPoses[1].rotation;
    EXPECT_EQ(q.x, 0.0);
    EXPECT_EQ(q.y, 0.7071067811865476);
    EXPECT_EQ(q.z, 0.0);
    EXPECT_EQ(q.w, 0.7071067811865476);
}

TEST(PresetParse, OptionalFieldsTakeTheirDefaults) {
    const PresetLoadResult r = parse(R"({"format": "motionlab-preset", "version": 1,
        "motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]}})");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    EXPECT_EQ(r.preset->name, "");
    EXPECT_FALSE(r.preset->motion.closed);
    EXPECT_EQ(r.preset->motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(r.preset->motion.subdivision.scheme, Scheme::Polyscrew);
    EXPECT_EQ(r.preset->motion.subdivision.levels, 4);
    EXPECT_EQ(r.preset->motion.subdivision.s, 0.5);
}

// [SECTION] Bad input: header

TEST(PresetParse, TopLevelMustBeAnObject) {
    expectError(parse("[1, 2]"), "", {"expected an object", "found an array of 2 elements"});
    expectError(parse("\"motion\""), "", {"expected an object", "found the string \"motion\""});
}

TEST(PresetParse, MissingFormatIsAnError) {
    expectError(parse(withHeader(R"("version": 1)")), "format",
                {"missing field", "expected the string \"motionlab-preset\""});
}

TEST(PresetParse, WrongFormatIsAnError) {
    expectError(parse(withHeader(R"("format": "gltf", "version": 1)")), "format",
                {"expected \"motionlab-preset\"", "found \"gltf\"", "not a motionlab preset"});
    expectError(parse(withHeader(R"("format": 1, "version": 1)")), "format",
                {"expected a string", "found the number 1"});
}

TEST(PresetParse, MissingVersionIsAnError) {
    expectError(parse(withHeader(R"("format": "motionlab-preset")")), "version",
                {"missing field", "expected the format version, an integer"});
}

TEST(PresetParse, NewerVersionIsAnErrorThatSaysSo) {
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 2)")), "version",
                {"format version 2", "written by a newer motionlab", "versions up to 1"});
}

TEST(PresetParse, VersionBeyond64BitsIsOutOfRangeWithTheRange) {
    // 2^64 - 1 fits nlohmann's unsigned integers; 2^64 and beyond are read as doubles, and are
    // integers out of range all the same, not "not an integer".
    const std::string range =
        "expected an integer from -9223372036854775808 to 9223372036854775807";
    expectError(
        parse(withHeader(R"("format": "motionlab-preset", "version": 18446744073709551615)")),
        "version", {range, "found the number 18446744073709551615", "which is out of range"});
    expectError(
        parse(withHeader(R"("format": "motionlab-preset", "version": 18446744073709551616)")),
        "version", {range, "found the number 1.8446744073709552e+19", "which is out of range"});
    expectError(
        parse(withHeader(R"("format": "motionlab-preset", "version": -9223372036854775809)")),
        "version", {range, "which is out of range"});
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 1e300)")), "version",
                {range, "found the number 1e+300", "which is out of range"});
}

TEST(PresetParse, VersionBelowOneIsAnError) {
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 0)")), "version",
                {"expected a format version of 1 or more", "found 0"});
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": -3)")), "version",
                {"found -3"});
}

TEST(PresetParse, VersionMustBeAnInteger) {
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 1.5)")), "version",
                {"expected an integer", "found the number 1.5"});
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": "1")")), "version",
                {"expected an integer", "found the string \"1\""});
}

TEST(PresetParse, NameMustBeAString) {
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 1, "name": 7)")),
                "name", {"expected a string", "found the number 7"});
}

TEST(PresetParse, MissingMotionIsAnError) {
    expectError(parse(R"({"format": "motionlab-preset", "version": 1})"), "motion",
                {"missing field", "expected an object"});
    expectError(parse(R"({"format": "motionlab-preset", "version": 1, "motion": []})"), "motion",
                {"expected an object", "found an empty array"});
}

// [SECTION] Serialisation and round trips

TEST(PresetSerialize, WritesFieldsInDocumentedOrderWithTwoSpaceIndent) {
    Preset preset;
    preset.name = "two poses";
    preset.motion.keyPoses = {KeyPose{Vec3(0, 0, 0), Quat(1, 0, 0, 0)},
                              KeyPose{Vec3(4, 1, 0.5), Quat(0.8, 0, 0.6, 0)}};
    preset.motion.interpolation = Interpolation::Decoupled;
    const std::string text = serializePreset(preset);
    EXPECT_EQ(text.rfind("{\n  \"format\": \"motionlab-preset\",\n  \"version\": 1,\n"
                         "  \"name\": \"two poses\",\n  \"motion\": {\n    \"keyposes\": [\n",
                         0),
              0u)
        << text;
    // glTF order [x, y, z, w] for Quat(w = 0.8, x = 0, y = 0.6, z = 0).
    EXPECT_TRUE(contains(text,
                         "      {\n        \"position\": [4.0, 1.0, 0.5],\n"
                         "        \"rotation\": [0.0, 0.6, 0.0, 0.8]\n      }\n    ],\n"))
        << text;
    const std::size_t keyPoses = text.find("\"keyposes\"");
    const std::size_t closed = text.find("\"closed\": false");
    const std::size_t interpolation = text.find("\"interpolation\": \"decoupled\"");
    EXPECT_LT(keyPoses, closed);
    EXPECT_LT(closed, interpolation);
    EXPECT_EQ(text.back(), '\n');
}

TEST(PresetSerialize, WritesSchemeAndLevelsAfterInterpolationAndSOnlyWhereItMatters) {
    Preset preset;
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1, 0, 0), Quat(1, 0, 0, 0)}};
    // The defaults: scheme and levels are written, s (unused by "polyscrew") is not.
    const std::string plain = serializePreset(preset);
    EXPECT_TRUE(contains(plain,
                         "    \"closed\": false,\n    \"interpolation\": \"screw\",\n"
                         "    \"scheme\": \"polyscrew\",\n    \"levels\": 4\n  }\n}\n"))
        << plain;
    EXPECT_FALSE(contains(plain, "\"s\""));
    // "jspline" always writes s, even at its default.
    preset.motion.subdivision = {Scheme::JSpline, 2, 0.5};
    EXPECT_TRUE(contains(serializePreset(preset),
                         "    \"scheme\": \"jspline\",\n    \"levels\": 2,\n    \"s\": 0.5\n  }"))
        << serializePreset(preset);
    preset.motion.subdivision = {Scheme::JSpline, 8, -1.5};
    EXPECT_TRUE(contains(serializePreset(preset), "\"levels\": 8,\n    \"s\": -1.5\n"));
    // Another scheme writes s only when it is not the default, so a kept value is not lost.
    preset.motion.subdivision = {Scheme::Jarek, 0, 0.5};
    EXPECT_FALSE(contains(serializePreset(preset), "\"s\""));
    preset.motion.subdivision = {Scheme::Jarek, 0, 3.0};
    EXPECT_TRUE(contains(serializePreset(preset), "\"levels\": 0,\n    \"s\": 3.0\n"));
}

TEST(PresetSerialize, NameThatIsNotUtf8IsWrittenWithReplacementCharacters) {
    Preset preset;
    preset.name = "bad \xff name";
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1, 0, 0), Quat(1, 0, 0, 0)}};
    const PresetLoadResult r = parse(serializePreset(preset));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->name, "bad \xEF\xBF\xBD name");
}

TEST(PresetSerialize, RoundTripIsBitExactForRandomKeyPoses) {
    std::mt19937_64 rng(20240607);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    // Positions up to 2^19 = 524288, inside the coordinate bound (kMaxCoordinate, 1e6).
    std::uniform_int_distribution<int> exponent(-30, 19);
    std::uniform_int_distribution<int> count(2, 12);
    for (int round = 0; round < 50; ++round) {
        Preset preset;
        preset.name = "random " + std::to_string(round);
        preset.motion.closed = round % 2 == 1;
        preset.motion.interpolation =
            round % 3 == 0 ? Interpolation::Decoupled : Interpolation::Screw;
        SubdivisionSettings& subdivision = preset.motion.subdivision;
        subdivision.scheme = kSchemes[static_cast<std::size_t>(round) % kSchemes.size()];
        subdivision.levels = round % (kMaxLevels + 1);
        // Any s in range for "jspline" (the others leave it at its default: no warning).
        if (subdivision.scheme == Scheme::JSpline)
            subdivision.s = kMinJSplineS + (kMaxJSplineS - kMinJSplineS) * (unit(rng) + 1) / 2;
        const int n = count(rng);
        for (int i = 0; i < n; ++i) {
            KeyPose k;
            for (int c = 0; c < 3; ++c)
                k.position[c] = std::ldexp(unit(rng), exponent(rng));
            const Quat q(unit(rng), unit(rng), unit(rng), unit(rng));
            k.rotation = q / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
            preset.motion.keyPoses.push_back(k);
        }
        const std::string text = serializePreset(preset);
        const PresetLoadResult once = parse(text);
        ASSERT_TRUE(once.ok()) << once.error->toString();
        EXPECT_TRUE(once.warnings.empty());
        expectBitExact(preset, *once.preset);
        // load -> save -> load: the text and the values are unchanged.
        const std::string again = serializePreset(*once.preset);
        EXPECT_EQ(again, text);
        const PresetLoadResult twice = parse(again);
        ASSERT_TRUE(twice.ok()) << twice.error->toString();
        expectBitExact(*once.preset, *twice.preset);
    }
}

TEST(PresetSerialize, RoundTripKeepsExtremeDoublesBitExact) {
    // The extremes a position may take: the coordinate bound itself and the double next to it,
    // the smallest doubles, and values whose shortest form has 17 digits.
    const double extremes[] = {-0.0,
                               std::numeric_limits<double>::denorm_min(),
                               -std::numeric_limits<double>::min(),
                               kMaxCoordinate,
                               -kMaxCoordinate,
                               std::nextafter(kMaxCoordinate, 0.0),
                               0.1,
                               1.0 / 3.0,
                               0.30000000000000004,
                               123456.78912345679};
    Preset preset;
    for (std::size_t i = 0; i + 2 < std::size(extremes); ++i)
        preset.motion.keyPoses.push_back(
            KeyPose{Vec3(extremes[i], extremes[i + 1], extremes[i + 2]), Quat(1, 0, 0, -0.0)});
    const PresetLoadResult r = parse(serializePreset(preset));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    expectBitExact(preset, *r.preset);
}
