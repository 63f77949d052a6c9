// Reading preset JSON (preset/json_reader.cpp): a byte order mark, malformed JSON with its line
// and column, numbers beyond a double, and the reader's warnings (unknown and duplicate fields,
// at most a hundred).
// [SECTION] JSON syntax
// [SECTION] Warnings
#include <gtest/gtest.h>

#include <string>

#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] JSON syntax

TEST(PresetParse, LeadingByteOrderMarkIsSkipped) {
    const PresetLoadResult r =
        parse("\xEF\xBB\xBF" + withHeader(R"("format": "motionlab-preset", "version": 1)"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
}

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

TEST(PresetParse, SyntaxErrorDeepInNestingIsReportedWithoutItsPath) {
    // The issue's reproducer: 1,000,000 open arrays and the end of the text. The path of the
    // value being read was rebuilt by copying at every level (84 s); a syntax error reports
    // line and column only, and this finishes at once.
    const int depth = 1000000;
    const PresetLoadResult r = parse(std::string(depth, '['));
    expectError(r, "", {"malformed JSON at line 1, column 1000001", "unexpected end of input"});
}

TEST(PresetParse, NumberOverflowDeepInNestingNamesItsPathAndDepth) {
    // The path is built only for the message, appended level by level (linear in the depth).
    // Containers below depth 64 are not kept (no section reads below depth 8): the path ends at
    // the outermost of them, and the message says how much deeper the number is.
    const int depth = 1000000;
    const std::string deep = std::string(depth, '[') + "[0, 1e999]" + std::string(depth, ']');
    const PresetLoadResult r =
        parse(withHeader(R"("format": "motionlab-preset", "version": 1, "deep": )" + deep));
    std::string path = "deep";
    for (int i = 0; i < 63; ++i)
        path += "[0]";
    expectError(r, path,
                {"holds a number too large for a double, 1e999, 999938 levels further down",
                 "line 1, column"});
    // Within the kept depth the path goes down to the number itself.
    const std::string shallow = std::string(50, '[') + "[0, 1e999]" + std::string(50, ']');
    path = "deep";
    for (int i = 0; i < 50; ++i)
        path += "[0]";
    expectError(
        parse(withHeader(R"("format": "motionlab-preset", "version": 1, "deep": )" + shallow)),
        path + "[1]", {"must be a finite number; 1e999 is too large for a double"});
}

TEST(PresetParse, ValuesBelowTheKeptDepthKeepTheirParentsRight) {
    // A key pose 70 levels deep in an unknown field: the file loads, the field is one warning.
    const std::string deep = std::string(70, '[') + std::string(70, ']');
    const PresetLoadResult r = parse(
        withHeader(R"("format": "motionlab-preset", "version": 1, "deep": {"a": )" + deep + "}"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, "deep");
}

TEST(PresetParse, ObjectOfManyKeysIsReadInLinearTime) {
    // 100,000 distinct unknown keys at the top level (1.3 MB): ordered_json searched them one
    // by one for every key (31 s); the reader's index finds each in logarithmic time.
    std::string text = R"({"format": "motionlab-preset", "version": 1)";
    for (int i = 0; i < 100000; ++i)
        text += ", \"x" + std::to_string(i) + "\": 0";
    text += R"(, "motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                         {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]}})";
    const PresetLoadResult r = parse(text);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 101u);
    EXPECT_EQ(r.warnings[0].path, "x0");
    EXPECT_EQ(r.warnings[99].path, "x99");
    EXPECT_EQ(r.warnings[100].message, "99900 more warnings not listed");
    EXPECT_EQ(r.preset->motion.keyPoses.size(), 2u);
}

TEST(PresetParse, DuplicatesAmongManyKeysAreFoundAndTheLastOneIsUsed) {
    // 20,000 unknown keys, then "name", 20,000 more, then "name" again and every one of the
    // first 20,000 again: each repeat is a duplicate, found through the index.
    std::string keys;
    for (int i = 0; i < 20000; ++i)
        keys += ", \"a" + std::to_string(i) + "\": 0";
    std::string more;
    for (int i = 0; i < 20000; ++i)
        more += ", \"b" + std::to_string(i) + "\": 0";
    const PresetLoadResult r =
        parse(withHeader(R"("format": "motionlab-preset", "version": 1, "name": "first")" + keys +
                         more + R"(, "name": "last")" + keys));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_EQ(r.preset->name, "last");
    ASSERT_EQ(r.warnings.size(), 101u);
    // Duplicates are noticed while reading, before the unknown fields are listed.
    EXPECT_EQ(r.warnings[0].path, "name");
    EXPECT_EQ(r.warnings[0].message, "duplicate field; only the last one is used");
    EXPECT_EQ(r.warnings[1].path, "a0");
    EXPECT_EQ(r.warnings[99].path, "a98");
    EXPECT_EQ(r.warnings[99].message, "duplicate field; only the last one is used");
    // 20,001 duplicates and 40,000 unknown fields, of which 100 are listed.
    EXPECT_EQ(r.warnings[100].message, "59901 more warnings not listed");
}

// [SECTION] Warnings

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
              "unknown field, ignored; the fields known here are position, rotation, time");
    EXPECT_EQ(r.warnings[1].path, "motion.smoothing");
    EXPECT_EQ(r.warnings[1].message,
              "unknown field, ignored; the fields known here are keyposes, closed, "
              "interpolation, scheme, levels, s, object");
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
