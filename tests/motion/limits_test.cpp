// The limits of what one command or the editor builds (motion/limits.h): the refined pose count
// without overflow, the highest level within kMaxRefinedPoses and the error that says so.
#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <vector>

#include "motion/limits.h"
#include "motion/motion.h"

using namespace motionlab;

namespace {

constexpr std::size_t kSizeMax = std::numeric_limits<std::size_t>::max();

SubdivisionSettings jarek(int levels) {
    return {Scheme::Jarek, levels, 0.5};
}

}  // namespace

TEST(Limits, RefinedPoseCountIsWhatSubdivideBuilds) {
    std::vector<Pose> keys(5);
    for (int i = 0; i < 5; ++i)
        keys[static_cast<std::size_t>(i)].O = {double(i), 0.5 * i * i, 0.0};
    for (const bool closed : {false, true})
        for (const Scheme scheme : kSchemes)
            for (const int levels : {0, 1, 2, 5}) {
                const SubdivisionSettings settings{scheme, levels, 0.5};
                Motion motion;
                motion.update(keys, closed, Interpolation::Screw, settings);
                EXPECT_EQ(refinedPoseCount(keys.size(), closed, settings),
                          motion.refinedPoses().size());
            }
    // Two open key poses, the even spacing of one screw.
    Motion two;
    two.update(std::vector<Pose>(2), false, Interpolation::Decoupled, jarek(3));
    EXPECT_EQ(two.refinedPoses().size(), refinedPoseCount(2, false, jarek(3)));
}

TEST(Limits, RefinedPoseCountOfMillionsOfKeyPosesDoesNotOverflow) {
    EXPECT_EQ(refinedPoseCount(20'000, false, jarek(8)), 5'119'745u);  // the 2.6 GB
    EXPECT_EQ(refinedPoseCount(20'000, true, jarek(8)), 5'120'000u);
    EXPECT_EQ(refinedPoseCount(10'000'000, true, jarek(8)), 2'560'000'000u);
    EXPECT_EQ(refinedPoseCount(10'000'000, false, {Scheme::Polyscrew, 8, 0.5}), 10'000'000u);
    EXPECT_EQ(refinedPoseCount(1, false, jarek(8)), 1u);
    EXPECT_EQ(refinedPoseCount(0, true, jarek(8)), 0u);
    EXPECT_EQ(refinedPoseCount(7, false, jarek(-3)), 7u);  // negative levels count as none
    // Saturated instead of wrapped, for any count and any levels.
    EXPECT_EQ(refinedPoseCount(kSizeMax, true, jarek(8)), kSizeMax);
    EXPECT_EQ(refinedPoseCount(kSizeMax / 256 + 1, false, jarek(8)), kSizeMax / 256 * 256 + 1);
    EXPECT_EQ(refinedPoseCount(kSizeMax / 256 + 2, false, jarek(8)), kSizeMax);
    EXPECT_EQ(refinedPoseCount(3, true, jarek(64)), kSizeMax);
    EXPECT_EQ(refinedPoseCount(3, true, jarek(1000)), kSizeMax);
}

TEST(Limits, TheHighestLevelWithinTheLimit) {
    EXPECT_EQ(kMaxRefinedPoses, 2'097'152u);
    EXPECT_EQ(highestLevelsWithinLimit(8'192, true, jarek(8)), 8);   // exactly the limit
    EXPECT_EQ(highestLevelsWithinLimit(8'192, false, jarek(8)), 8);  // one less
    EXPECT_EQ(highestLevelsWithinLimit(8'193, false, jarek(8)), 7);  // one more at 8
    EXPECT_EQ(highestLevelsWithinLimit(20'000, false, jarek(8)), 6);
    EXPECT_EQ(highestLevelsWithinLimit(20'000, false, jarek(5)), 5);  // never raised
    EXPECT_EQ(highestLevelsWithinLimit(2'097'152, true, jarek(8)), 0);
    EXPECT_EQ(highestLevelsWithinLimit(2'097'153, true, jarek(8)), -1);
    EXPECT_EQ(highestLevelsWithinLimit(3'000'000, false, {Scheme::Polyscrew, 8, 0.5}), -1);
}

TEST(Limits, TheErrorNamesTheLimitTheFigureAndWhatLowersIt) {
    MotionSpec spec;
    spec.keyPoses.assign(8'193, KeyPose{});
    spec.subdivision = jarek(7);
    EXPECT_FALSE(checkRefinedPoseLimit(spec, "--levels").has_value());
    spec.subdivision.levels = 8;
    const std::optional<FieldError> error = checkRefinedPoseLimit(spec, "--levels");
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->field, "levels");
    EXPECT_EQ(error->message,
              "8193 key poses (open) at 8 levels ask for 2097153 refined poses, more than the "
              "limit of 2097152 (about 1.0 GB); lower --levels to 7 or fewer");
    spec.closed = true;  // 8,193 * 256
    EXPECT_NE(checkRefinedPoseLimit(spec, "--levels")
                  ->message.find("(closed) at 8 levels ask for "
                                 "2097408 refined poses"),
              std::string::npos);
    spec.subdivision.scheme = Scheme::Polyscrew;  // the key poses themselves
    EXPECT_FALSE(checkRefinedPoseLimit(spec, "--levels").has_value());
}
