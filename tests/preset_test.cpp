// Presets: parsing with precise diagnostics, serialisation, round trips, files, shipped presets.
// [SECTION] Helpers
// [SECTION] Valid documents
// [SECTION] Bad input: JSON syntax
// [SECTION] Bad input: header
// [SECTION] Bad input: motion section
// [SECTION] Subdivision settings
// [SECTION] Warnings
// [SECTION] Serialisation and round trips
// [SECTION] Files: loading
// [SECTION] Files: atomic save
// [SECTION] Shipped presets
#include <gtest/gtest.h>

#include <sys/stat.h>  // mkfifo
#include <sys/wait.h>  // waitpid
#include <unistd.h>    // getpid, geteuid, fork, setuid

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "math/quaternion.h"
#include "motion/subdivision.h"
#include "preset/preset.h"

using namespace motionlab;

namespace {

// [SECTION] Helpers

constexpr const char* kLabel = "test.json";

PresetLoadResult parse(const std::string& text) {
    return parsePreset(text, kLabel);
}

// A valid preset whose motion section holds the given key poses array and extra fields.
std::string withKeyPoses(const std::string& keyPoses, const std::string& motionExtra = "") {
    return R"({"format": "motionlab-preset", "version": 1, "name": "t", "motion": {"keyposes": )" +
           keyPoses + motionExtra + "}}";
}

// A valid preset whose first key pose has the given position and rotation texts.
std::string withFirstKeyPose(const std::string& position, const std::string& rotation) {
    return withKeyPoses(R"([{"position": )" + position + R"(, "rotation": )" + rotation +
                        R"(}, {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])");
}

// A valid preset with the given header fields (format, version, name) and a valid motion.
std::string withHeader(const std::string& header) {
    return "{" + header +
           R"(, "motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                        {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]}})";
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Asserts that parsing failed with an error on the test file, at path, whose message contains
// every one of parts.
void expectError(const PresetLoadResult& result, const std::string& path,
                 std::initializer_list<std::string> parts) {
    ASSERT_FALSE(result.ok());
    ASSERT_TRUE(result.error.has_value());
    EXPECT_EQ(result.error->file, kLabel);
    EXPECT_EQ(result.error->path, path);
    for (const std::string& part : parts)
        EXPECT_TRUE(contains(result.error->message, part))
            << "message: " << result.error->message << "\nexpected to contain: " << part;
}

bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Bit-exact equality of two presets, field by field.
void expectBitExact(const Preset& a, const Preset& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.motion.closed, b.motion.closed);
    EXPECT_EQ(a.motion.interpolation, b.motion.interpolation);
    EXPECT_EQ(a.motion.subdivision.scheme, b.motion.subdivision.scheme);
    EXPECT_EQ(a.motion.subdivision.levels, b.motion.subdivision.levels);
    EXPECT_TRUE(sameBits(a.motion.subdivision.s, b.motion.subdivision.s))
        << a.motion.subdivision.s << " vs " << b.motion.subdivision.s;
    ASSERT_EQ(a.motion.keyPoses.size(), b.motion.keyPoses.size());
    for (std::size_t i = 0; i < a.motion.keyPoses.size(); ++i) {
        const KeyPose& p = a.motion.keyPoses[i];
        const KeyPose& q = b.motion.keyPoses[i];
        for (int c = 0; c < 3; ++c)
            EXPECT_TRUE(sameBits(p.position[c], q.position[c]))
                << "key pose " << i << " [" << c << "]";
        for (int c = 0; c < 4; ++c)
            EXPECT_TRUE(sameBits(p.rotation[c], q.rotation[c])) << "key pose " << i << " q" << c;
    }
}

}  // namespace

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

TEST(PresetParse, LeadingByteOrderMarkIsSkipped) {
    const PresetLoadResult r =
        parse("\xEF\xBB\xBF" + withHeader(R"("format": "motionlab-preset", "version": 1)"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
}

TEST(PresetParse, DiagnosticToStringNamesFileFieldAndMessage) {
    EXPECT_EQ((PresetDiagnostic{"a.json", "motion.closed", "expected a boolean"}).toString(),
              "a.json: motion.closed: expected a boolean");
    EXPECT_EQ((PresetDiagnostic{"a.json", "", "file not found"}).toString(),
              "a.json: file not found");
}

// [SECTION] Bad input: JSON syntax

TEST(PresetParse, SyntaxErrorReportsLineAndColumn) {
    // The comma after "version": 1 is missing; the parser notices at the string "motion",
    // which ends on line 4 at column 10.
    const PresetLoadResult r = parse(
        "{\n"
        "  \"format\": \"motionlab-preset\",\n"
        "  \"version\": 1\n"
        "  \"motion\": {}\n"
        "}\n");
    expectError(r, "", {"malformed JSON", "line 4, column 10", "expected '}'"});
    EXPECT_EQ(r.error->toString().rfind("test.json: malformed JSON at line 4, column 10: ", 0), 0u)
        << r.error->toString();
}

TEST(PresetParse, ColumnCountsCharactersNotBytes) {
    // "é" is two bytes in UTF-8 but one column; the stray x is the 12th character of line 2.
    const PresetLoadResult r = parse("{\n\"name\": \"é\"x}");
    expectError(r, "", {"line 2, column 12"});
}

TEST(PresetParse, TrailingTextAfterTheDocumentIsAnError) {
    expectError(parse(withHeader(R"("format": "motionlab-preset", "version": 1)") + " {}"), "",
                {"malformed JSON", "line 2", "expected end of input"});
}

TEST(PresetParse, CommentsAreNotJson) {
    expectError(parse("{ // a comment\n}"), "", {"malformed JSON", "line 1, column 3"});
}

TEST(PresetParse, EmptyTextIsAnError) {
    expectError(parse(""), "", {"the file is empty", "expected a motionlab preset"});
    expectError(parse(" \n\t\r\n"), "", {"the file is empty"});
}

TEST(PresetParse, BinaryGarbageIsMalformedJsonWithValidUtf8Message) {
    const PresetLoadResult r = parse(std::string("\x89PNG\r\n\x1a\n\0\0\xff", 11));
    expectError(r, "", {"malformed JSON", "line 1, column 1"});
    // The raw bytes nlohmann quotes are replaced by U+FFFD, so the message is valid text.
    EXPECT_FALSE(contains(r.error->message, "\x89"));
}

TEST(PresetParse, NumberTooLargeForADoubleIsNotFinite) {
    // nlohmann refuses 1e999 while parsing; the error still names the field and the place.
    const PresetLoadResult r = parse(withFirstKeyPose("[0, 1e999, 0]", "[0, 0, 0, 1]"));
    expectError(r, "motion.keyposes[0].position[1]",
                {"must be a finite number", "1e999", "too large for a double", "line 1"});
    expectError(parse(withFirstKeyPose("[0, 0, 0]", "[0, 0, 0, -1e400]")),
                "motion.keyposes[0].rotation[3]", {"must be a finite number", "-1e400"});
}

TEST(PresetParse, EveryTruncationOfAValidPresetIsAnError) {
    const std::string full = withFirstKeyPose("[0, 1.5, -2]", "[0, 0, 0, 1]");
    ASSERT_TRUE(parse(full).ok());
    for (std::size_t n = 0; n < full.size(); ++n) {
        const PresetLoadResult r = parse(full.substr(0, n));
        ASSERT_FALSE(r.ok()) << "prefix of " << n << " bytes";
        EXPECT_EQ(r.error->file, kLabel);
        EXPECT_TRUE(contains(r.error->message, n == 0 ? "empty" : "line 1, column"))
            << "prefix of " << n << " bytes: " << r.error->message;
    }
}

TEST(PresetParse, DeepNestingInAnUnknownFieldIsOnlyAWarning) {
    const int depth = 100000;
    const std::string deep = std::string(depth, '[') + std::string(depth, ']');
    const PresetLoadResult r =
        parse(withHeader(R"("format": "motionlab-preset", "version": 1, "deep": )" + deep));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "deep");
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
    expectError(
        parse(withHeader(R"("format": "motionlab-preset", "version": 18446744073709551615)")),
        "version", {"expected an integer no larger than 9223372036854775807"});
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

// [SECTION] Bad input: motion section

TEST(PresetParse, MissingMotionIsAnError) {
    expectError(parse(R"({"format": "motionlab-preset", "version": 1})"), "motion",
                {"missing field", "expected an object"});
    expectError(parse(R"({"format": "motionlab-preset", "version": 1, "motion": []})"), "motion",
                {"expected an object", "found an empty array"});
}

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

// [SECTION] Subdivision settings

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

TEST(PresetParse, UnknownFieldsAreWarningsWithTheirPaths) {
    const PresetLoadResult r = parse(R"({"format": "motionlab-preset", "version": 1,
        "extra": 1, "my key": {},
        "motion": {"smoothing": "four-point",
                   "keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                {"position": [1, 0, 0], "rotation": [0, 0, 0, 1], "speed": 2}]}})");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 4u);
    EXPECT_EQ(r.warnings[0].path, "motion.keyposes[1].speed");
    EXPECT_EQ(r.warnings[0].message,
              "unknown field, ignored; the fields known here are position, rotation");
    EXPECT_EQ(r.warnings[1].path, "motion.smoothing");
    EXPECT_EQ(r.warnings[1].message,
              "unknown field, ignored; the fields known here are keyposes, closed, "
              "interpolation, scheme, levels, s");
    EXPECT_EQ(r.warnings[2].path, "extra");
    EXPECT_TRUE(contains(r.warnings[2].message, "format, version, name, motion"));
    EXPECT_EQ(r.warnings[3].path, "[\"my key\"]");
    for (const PresetDiagnostic& w : r.warnings)
        EXPECT_EQ(w.file, kLabel);
}

TEST(PresetParse, DuplicateFieldIsAWarningAndTheLastOneIsUsed) {
    const PresetLoadResult r = parse(
        withHeader(R"("format": "motionlab-preset", "version": 1, "name": "a", "name": "b")"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->name, "b");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "name");
    EXPECT_EQ(r.warnings[0].message, "duplicate field; only the last one is used");
}

TEST(PresetParse, WarningsStopAfterAHundredWithACount) {
    std::string extra;
    for (int i = 0; i < 150; ++i)
        extra += ", \"x" + std::to_string(i) + "\": 0";
    const PresetLoadResult r =
        parse(withHeader(R"("format": "motionlab-preset", "version": 1)" + extra));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 101u);
    EXPECT_EQ(r.warnings[99].path, "x99");
    EXPECT_EQ(r.warnings[100].message, "50 more warnings not listed");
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
    std::uniform_int_distribution<int> exponent(-30, 30);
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
    const double extremes[] = {-0.0,
                               std::numeric_limits<double>::denorm_min(),
                               -std::numeric_limits<double>::min(),
                               std::numeric_limits<double>::max(),
                               std::numeric_limits<double>::lowest(),
                               0.1,
                               1.0 / 3.0,
                               9007199254740993.0,
                               1e22,
                               123456789.12345679};
    Preset preset;
    for (std::size_t i = 0; i + 2 < std::size(extremes); ++i)
        preset.motion.keyPoses.push_back(
            KeyPose{Vec3(extremes[i], extremes[i + 1], extremes[i + 2]), Quat(1, 0, 0, -0.0)});
    const PresetLoadResult r = parse(serializePreset(preset));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    expectBitExact(preset, *r.preset);
}

namespace {

namespace fs = std::filesystem;

// A fresh empty folder for each test, removed afterwards.
class PresetFile : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() /
               ("motionlab-preset-test-" + std::to_string(::getpid()) + "-" + test);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }

    fs::path dir_;
};

Preset twoPosePreset(const std::string& name) {
    Preset preset;
    preset.name = name;
    preset.motion.keyPoses = {KeyPose{Vec3(0, 0, 0), Quat(1, 0, 0, 0)},
                              KeyPose{Vec3(4, 1, 0), Quat(0.8, 0, 0.6, 0)}};
    return preset;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

// The names in folder, sorted: shows any temporary file a save left behind.
std::vector<std::string> entries(const fs::path& folder) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The uid and gid of "nobody" on Debian.
constexpr uid_t kNobody = 65534;

// Runs job with permission checks in force and returns the text it returns. As root (CI runs
// tests as root, and root bypasses file permissions), job runs in a forked child that has
// switched to the user nobody, and its text comes back through a pipe; a child that cannot
// drop its privileges returns "setuid failed".
std::string runUnprivileged(const std::function<std::string()>& job) {
    if (::geteuid() != 0) return job();
    int fds[2];
    if (::pipe(fds) != 0) return "pipe failed";
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::string text =
            (::setgid(kNobody) == 0 && ::setuid(kNobody) == 0) ? job() : "setuid failed";
        const char* p = text.data();
        std::size_t left = text.size();
        while (left > 0) {
            const ssize_t n = ::write(fds[1], p, left);
            if (n <= 0) break;
            p += n;
            left -= static_cast<std::size_t>(n);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return text;
}

// Gives folder (and everything in it) to nobody, so that its mode bits bind nobody as owner.
void giveToNobody(const fs::path& folder) {
    if (::geteuid() != 0) return;
    EXPECT_EQ(::chown(folder.c_str(), kNobody, kNobody), 0);
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        EXPECT_EQ(::chown(e.path().c_str(), kNobody, kNobody), 0);
}

void expectFileError(const std::optional<PresetDiagnostic>& error, const fs::path& file,
                     std::initializer_list<std::string> parts) {
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->file, file.string());
    EXPECT_EQ(error->path, "");
    for (const std::string& part : parts)
        EXPECT_TRUE(contains(error->message, part))
            << "message: " << error->message << "\nexpected to contain: " << part;
}

}  // namespace

// [SECTION] Files: loading

TEST_F(PresetFile, LoadingAMissingFileIsAnError) {
    const fs::path file = dir_ / "nowhere.json";
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, file, {"file not found"});
    EXPECT_EQ(r.error->toString(), file.string() + ": file not found");
}

TEST_F(PresetFile, LoadingAFolderIsAnError) {
    const PresetLoadResult r = loadPreset(dir_);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, dir_, {"is a folder, not a preset file"});
}

TEST_F(PresetFile, LoadingADeviceIsAnError) {
    const PresetLoadResult r = loadPreset("/dev/zero");
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, "/dev/zero", {"is not a regular file"});
}

TEST_F(PresetFile, LoadingAnUnreadableFileIsAnError) {
    const fs::path file = dir_ / "secret.json";
    writeText(file, serializePreset(twoPosePreset("secret")));
    giveToNobody(dir_);
    fs::permissions(file, fs::perms::none);
    const std::string message = runUnprivileged([&] {
        const PresetLoadResult r = loadPreset(file);
        return r.ok() ? std::string("loaded") : r.error->toString();
    });
    EXPECT_EQ(message, file.string() + ": cannot be read: Permission denied");
}

TEST_F(PresetFile, LoadingAnEmptyFileIsAnError) {
    const fs::path file = dir_ / "empty.json";
    writeText(file, "");
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, file, {"the file is empty"});
}

TEST_F(PresetFile, LoadErrorsNameTheFileAndTheField) {
    const fs::path file = dir_ / "bad.json";
    writeText(file, withFirstKeyPose("[0, 0, \"z\"]", "[0, 0, 0, 1]"));
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->toString(), file.string() +
                                       ": motion.keyposes[0].position[2]: expected a number, "
                                       "found the string \"z\"");
}

// [SECTION] Files: atomic save

TEST_F(PresetFile, SaveThenLoadGivesTheSamePresetBitExact) {
    const fs::path file = dir_ / "motion.json";
    Preset preset = twoPosePreset("saved");
    preset.motion.keyPoses[1].position = Vec3(0.1, 1.0 / 3.0, -2.5e-300);
    ASSERT_FALSE(savePreset(file, preset).has_value());
    EXPECT_EQ(readText(file), serializePreset(preset));
    const PresetLoadResult r = loadPreset(file);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    expectBitExact(preset, *r.preset);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveReplacesAnExistingFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    ASSERT_FALSE(savePreset(file, twoPosePreset("new")).has_value());
    EXPECT_EQ(readText(file), serializePreset(twoPosePreset("new")));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveKeepsThePermissionsOfTheReplacedFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    const fs::perms mode = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read;
    fs::permissions(file, mode);
    ASSERT_FALSE(savePreset(file, twoPosePreset("new")).has_value());
    EXPECT_EQ(fs::status(file).permissions(), mode);
}

TEST_F(PresetFile, SavingIntoAMissingFolderFailsCleanly) {
    const fs::path file = dir_ / "missing" / "motion.json";
    const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
    expectFileError(error, file, {"not saved", "the folder", "missing", "does not exist"});
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
    EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(PresetFile, FailedSaveLeavesTheTargetIntactAndNoTemporaryFile) {
    // The target is a folder that holds a file: the rename fails even for root.
    const fs::path file = dir_ / "motion.json";
    fs::create_directory(file);
    writeText(file / "keep.txt", "keep me");
    const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
    expectFileError(error, file, {"not saved", "cannot replace the file"});
    EXPECT_EQ(readText(file / "keep.txt"), "keep me");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
    EXPECT_EQ(entries(file), std::vector<std::string>{"keep.txt"});
}

TEST_F(PresetFile, SaveDoesNotReplaceAFileThatIsNotRegular) {
    // rename would replace a FIFO (or a device) with a regular file; the save refuses instead.
    const fs::path file = dir_ / "pipe.json";
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
    expectFileError(savePreset(file, twoPosePreset("x")), file,
                    {"not saved", "exists and is not a regular file"});
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(file)));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"pipe.json"});
}

TEST_F(PresetFile, SavingIntoAReadOnlyFolderFailsAndKeepsTheOldFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    giveToNobody(dir_);
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string message = runUnprivileged([&] {
        const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
        return error ? error->toString() : std::string("saved");
    });
    fs::permissions(dir_, fs::perms::owner_all);
    EXPECT_EQ(message, file.string() +
                           ": not saved: cannot create a temporary file in the folder: "
                           "Permission denied");
    EXPECT_EQ(readText(file), "old content");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveRefusesAPresetThatWouldNotLoad) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    Preset onePose = twoPosePreset("x");
    onePose.motion.keyPoses.pop_back();
    const std::optional<PresetDiagnostic> error = savePreset(file, onePose);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->file, file.string());
    EXPECT_EQ(error->path, "motion.keyposes");
    EXPECT_EQ(error->message,
              "not saved, because the preset would not load: expected at least 2 key poses, "
              "found 1");

    Preset tooFine = twoPosePreset("x");
    tooFine.motion.subdivision.levels = kMaxLevels + 1;
    const std::optional<PresetDiagnostic> levels = savePreset(file, tooFine);
    ASSERT_TRUE(levels.has_value());
    EXPECT_EQ(levels->path, "motion.levels");
    EXPECT_EQ(levels->message,
              "not saved, because the preset would not load: expected an integer from 0 to 8, "
              "found the number 9");

    Preset badS = twoPosePreset("x");
    badS.motion.subdivision = {Scheme::JSpline, 4, std::numeric_limits<double>::quiet_NaN()};
    const std::optional<PresetDiagnostic> s = savePreset(file, badS);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->path, "motion.s");
    EXPECT_TRUE(contains(s->message, "expected a number from -1.5 to 4, found null")) << s->message;

    Preset notFinite = twoPosePreset("x");
    notFinite.motion.keyPoses[0].position.y = std::numeric_limits<double>::quiet_NaN();
    const std::optional<PresetDiagnostic> nan = savePreset(file, notFinite);
    ASSERT_TRUE(nan.has_value());
    EXPECT_EQ(nan->path, "motion.keyposes[0].position[1]");
    EXPECT_TRUE(contains(nan->message, "not saved")) << nan->message;

    EXPECT_EQ(readText(file), "old content");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SavingToAFolderPathIsAnError) {
    const fs::path file = dir_ / "";
    expectFileError(savePreset(file, twoPosePreset("x")), file, {"not saved", "names a folder"});
    EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(PresetFile, SaveWithABareFileNameWritesIntoTheCurrentFolder) {
    const fs::path previous = fs::current_path();
    fs::current_path(dir_);
    const std::optional<PresetDiagnostic> error = savePreset("bare.json", twoPosePreset("x"));
    fs::current_path(previous);
    EXPECT_FALSE(error.has_value()) << error->toString();
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"bare.json"});
}

TEST_F(PresetFile, SaveWorksForTheLongestFileName) {
    // 255 bytes, the usual limit; the temporary name must not exceed it.
    const std::string name = std::string(250, 'a') + ".json";
    ASSERT_FALSE(savePreset(dir_ / name, twoPosePreset("x")).has_value());
    EXPECT_EQ(entries(dir_), std::vector<std::string>{name});
}

// [SECTION] Shipped presets

namespace {

const fs::path kPresetFolder = fs::path(MOTIONLAB_SOURCE_DIR) / "presets";

Preset loadShipped(const std::string& name) {
    const PresetLoadResult r = loadPreset(kPresetFolder / name);
    if (!r.ok()) ADD_FAILURE() << r.error->toString();
    return r.preset.value_or(Preset{});
}

// The rotation angles between consecutive key poses (and from the last to the first of a
// closed loop).
std::vector<double> turnAngles(const MotionSpec& motion) {
    std::vector<double> angles;
    const std::size_t n = motion.keyPoses.size();
    for (std::size_t i = 0; i < (motion.closed ? n : n - 1); ++i) {
        const Quat& a = motion.keyPoses[i].rotation;
        const Quat& b = motion.keyPoses[(i + 1) % n].rotation;
        angles.push_back(rotationAngle(b * glm::conjugate(a)));
    }
    return angles;
}

// The unit axis of the rotation that takes a to b (b a^-1), for a rotation of more than 1e-6.
Vec3 relativeAxis(const Quat& a, const Quat& b) {
    const Quat r = b * glm::conjugate(a);
    return glm::normalize(Vec3(r.x, r.y, r.z));
}

}  // namespace

TEST(ShippedPresets, AllLoadWithoutErrorsOrWarnings) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        names.push_back(e.path().filename().string());
        const PresetLoadResult r = loadPreset(e.path());
        ASSERT_TRUE(r.ok()) << r.error->toString();
        for (const PresetDiagnostic& w : r.warnings)
            ADD_FAILURE() << w.toString();
        for (const KeyPose& k : r.preset->motion.keyPoses)
            EXPECT_TRUE(isUnit(k.rotation, 1e-12)) << e.path();
        // Shipped files are written as motionlab writes them: an editor save changes no text.
        EXPECT_EQ(serializePreset(*r.preset), readText(e.path())) << e.path();
    }
    std::sort(names.begin(), names.end());
    const std::vector<std::string> required = {"compare-decoupled.json", "default.json",
                                               "flying-loop.json",       "flying-path.json",
                                               "screwbender.json",       "two-poses.json"};
    EXPECT_TRUE(std::includes(names.begin(), names.end(), required.begin(), required.end()));
}

TEST(ShippedPresets, DefaultIsAnOpenScrewMotionOfFourOrFivePoses) {
    const Preset p = loadShipped("default.json");
    EXPECT_GE(p.motion.keyPoses.size(), 4u);
    EXPECT_LE(p.motion.keyPoses.size(), 5u);
    EXPECT_FALSE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
}

TEST(ShippedPresets, TwoPosesTurnALongWayAboutATiltedAxisWhileMoving) {
    const Preset p = loadShipped("two-poses.json");
    ASSERT_EQ(p.motion.keyPoses.size(), 2u);
    const KeyPose& s = p.motion.keyPoses[0];
    const KeyPose& e = p.motion.keyPoses[1];
    EXPECT_GT(rotationAngle(e.rotation * glm::conjugate(s.rotation)), kPi / 2);
    const Vec3 axis = relativeAxis(s.rotation, e.rotation);
    for (int c = 0; c < 3; ++c)
        EXPECT_LT(std::abs(axis[c]), 0.95) << "axis along a world axis";
    EXPECT_GT(glm::length(e.position - s.position), 1.0);
}

TEST(ShippedPresets, FlyingPathTurnsAboutDifferentAxes) {
    const Preset p = loadShipped("flying-path.json");
    ASSERT_GE(p.motion.keyPoses.size(), 6u);
    // Collect the axes of the rotations between consecutive poses that differ by more than
    // 20 degrees from every axis seen so far (in either direction).
    std::vector<Vec3> distinct;
    for (std::size_t i = 0; i + 1 < p.motion.keyPoses.size(); ++i) {
        const Vec3 axis =
            relativeAxis(p.motion.keyPoses[i].rotation, p.motion.keyPoses[i + 1].rotation);
        const bool seen = std::any_of(distinct.begin(), distinct.end(), [&](const Vec3& d) {
            return std::abs(glm::dot(d, axis)) > std::cos(20.0 * kPi / 180.0);
        });
        if (!seen) distinct.push_back(axis);
    }
    EXPECT_GE(distinct.size(), 4u);
}

TEST(ShippedPresets, FlyingLoopIsAClosedBSplineCircuitWithModerateTurns) {
    const Preset p = loadShipped("flying-loop.json");
    EXPECT_TRUE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(p.motion.subdivision.scheme, Scheme::BSpline);
    EXPECT_EQ(p.motion.subdivision.levels, 4);
    ASSERT_GE(p.motion.keyPoses.size(), 6u);
    // Every neighbour turns, and none nearly half a turn (where smoothing breaks down).
    for (const double angle : turnAngles(p.motion)) {
        EXPECT_GT(angle, 0.3);
        EXPECT_LT(angle, 1.5);
    }
}

TEST(ShippedPresets, ScrewBenderTurnsEveryControlPoseAndUsesJarek) {
    const Preset p = loadShipped("screwbender.json");
    EXPECT_FALSE(p.motion.closed);
    EXPECT_EQ(p.motion.interpolation, Interpolation::Screw);
    EXPECT_EQ(p.motion.subdivision.scheme, Scheme::Jarek);
    EXPECT_EQ(p.motion.subdivision.levels, 4);
    ASSERT_GE(p.motion.keyPoses.size(), 5u);
    for (const double angle : turnAngles(p.motion)) {
        EXPECT_GT(angle, 0.9);
        EXPECT_LT(angle, 1.5);
    }
}

TEST(ShippedPresets, CompareDecoupledHasTheScrewBenderPosesWithLerpAndSlerp) {
    const Preset screws = loadShipped("screwbender.json");
    const Preset decoupled = loadShipped("compare-decoupled.json");
    EXPECT_EQ(decoupled.motion.interpolation, Interpolation::Decoupled);
    EXPECT_EQ(decoupled.motion.subdivision.scheme, Scheme::FourPoint);
    EXPECT_EQ(decoupled.motion.subdivision.levels, screws.motion.subdivision.levels);
    EXPECT_EQ(decoupled.motion.closed, screws.motion.closed);
    // The same control poses, bit for bit: only the averaging differs.
    ASSERT_EQ(decoupled.motion.keyPoses.size(), screws.motion.keyPoses.size());
    for (std::size_t i = 0; i < screws.motion.keyPoses.size(); ++i) {
        EXPECT_EQ(decoupled.motion.keyPoses[i].position, screws.motion.keyPoses[i].position);
        EXPECT_EQ(decoupled.motion.keyPoses[i].rotation, screws.motion.keyPoses[i].rotation);
    }
}

TEST(ShippedPresets, SmoothedPresetsKeepEveryFourPointStencilWellUnderAHalfTurn) {
    // The edge rule averages V_h and V_k, three segments apart (with the phantom poses beyond
    // the ends of an open motion); near a half-turn that average could take the other way
    // round (docs/subdivision.md, Limits).
    int smoothed = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        const Preset p = loadShipped(e.path().filename().string());
        const MotionSpec& m = p.motion;
        if (m.subdivision.scheme == Scheme::Polyscrew) continue;
        ++smoothed;
        std::vector<Quat> q;
        for (const KeyPose& k : m.keyPoses)
            q.push_back(k.rotation);
        const std::size_t n = q.size();
        std::vector<std::pair<Quat, Quat>> stencils;
        if (m.closed) {
            for (std::size_t i = 0; i < n; ++i)
                stencils.emplace_back(q[(i + n - 1) % n], q[(i + 2) % n]);
        } else {
            // The rotations of the phantoms S(V_0, -1, V_1) and S(V_{n-1}, -1, V_{n-2}).
            std::vector<Quat> extended = {q[0] * glm::conjugate(q[1]) * q[0]};
            extended.insert(extended.end(), q.begin(), q.end());
            extended.push_back(q[n - 1] * glm::conjugate(q[n - 2]) * q[n - 1]);
            for (std::size_t i = 0; i + 1 < n; ++i)
                stencils.emplace_back(extended[i], extended[i + 3]);
        }
        for (const auto& [h, k] : stencils)
            EXPECT_LT(rotationAngle(k * glm::conjugate(h)), 2.6) << e.path();
    }
    EXPECT_EQ(smoothed, 3);
}
