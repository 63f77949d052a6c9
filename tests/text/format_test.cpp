// Numbers and JSON paths as text (text/format.h), against independent computations: strtod for
// the round trip, hand-written expectations for paths.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include "text/format.h"

namespace motionlab {
namespace {

TEST(TextFormat, NumbersAreTheShortestTextThatReadsBackExactly) {
    std::mt19937_64 engine(42);
    for (int i = 0; i < 20000; ++i) {
        // Random bit patterns cover every exponent; the ones that are not finite are skipped.
        const double v = std::bit_cast<double>(engine());
        if (!std::isfinite(v)) continue;
        const std::string text = text::formatNumber(v);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)),
                  std::bit_cast<std::uint64_t>(v))
            << text;
        std::string appended = "x";
        text::appendNumber(appended, v);
        ASSERT_EQ(appended, "x" + text);
    }
    EXPECT_EQ(text::formatNumber(0.5), "0.5");
    EXPECT_EQ(text::formatNumber(0.1), "0.1");
    EXPECT_EQ(text::formatNumber(-2.0), "-2");
    EXPECT_EQ(text::formatNumber(1e300), "1e+300");
}

TEST(TextFormat, ValuesThatAreNotFiniteAreNamedInMessagesAndNullInJson) {
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(text::formatNumber(inf), "inf");
    EXPECT_EQ(text::formatNumber(-inf), "-inf");
    EXPECT_EQ(text::formatNumber(std::nan("")), "nan");
    for (const double v : {inf, -inf, std::nan("")}) {
        std::string json = "[";
        text::appendNumber(json, v);
        EXPECT_EQ(json, "[null");
    }
}

TEST(TextFormat, PathsJoinFieldsAndElementsAndQuoteKeysThatAreNotIdentifiers) {
    EXPECT_EQ(text::childPath("", "motion"), "motion");
    EXPECT_EQ(text::childPath("motion", "keyposes"), "motion.keyposes");
    EXPECT_EQ(text::elementPath("motion.keyposes", 2), "motion.keyposes[2]");
    EXPECT_EQ(text::childPath("bugs", "my key"), "bugs[\"my key\"]");
    EXPECT_EQ(text::childPath("", "2nd"), "[\"2nd\"]");
    EXPECT_EQ(text::childPath("a", "say \"hi\""), "a[\"say \\\"hi\\\"\"]");
    EXPECT_EQ(text::joinPath("motion", "keyposes[1].rotation"), "motion.keyposes[1].rotation");
    EXPECT_EQ(text::joinPath("bugs", "[2].mass"), "bugs[2].mass");
    EXPECT_EQ(text::joinPath("bugs", ".dt"), "bugs.dt");
    EXPECT_EQ(text::joinPath("", "dt"), "dt");
    EXPECT_EQ(text::joinPath("motion", ""), "motion");
}

TEST(TextFormat, PathsAppendedInPlaceReadAsTheCopyingOnes) {
    std::string path;
    text::appendChildPath(path, "bugs");
    text::appendElementPath(path, 12);
    text::appendChildPath(path, "my key");
    text::appendChildPath(path, "mass");
    text::appendElementPath(path, 18446744073709551615u);
    EXPECT_EQ(path, "bugs[12][\"my key\"].mass[18446744073709551615]");
    EXPECT_EQ(path,
              text::elementPath(
                  text::childPath(
                      text::childPath(text::elementPath(text::childPath("", "bugs"), 12), "my key"),
                      "mass"),
                  18446744073709551615u));
}

TEST(TextFormat, LongInputIsCutAtACharacterBoundaryAndInvalidUtf8Replaced) {
    EXPECT_EQ(text::cutForMessage("short"), "short");
    EXPECT_EQ(text::quoteForMessage("short"), "\"short\"");
    const std::string longAscii(100, 'a');
    EXPECT_EQ(text::cutForMessage(longAscii), std::string(40, 'a') + "...");
    // 39 ASCII bytes, then a 2-byte character straddling byte 40: the cut keeps it out whole.
    const std::string straddling = std::string(39, 'a') + "\xC3\xA9" + std::string(10, 'b');
    EXPECT_EQ(text::cutForMessage(straddling), std::string(39, 'a') + "...");
    EXPECT_EQ(text::quoteForMessage("\xFF"), "\"\xEF\xBF\xBD\"");  // U+FFFD
}

}  // namespace
}  // namespace motionlab
