// The sample and key plans (export/bake.h): which times a motion is baked at, which steps of a
// bug world are recorded, and the rule that keeps the stored float times strictly increasing.
#include <gtest/gtest.h>

#include "export/bake.h"
#include "export_support.h"

namespace motionlab::test {
namespace {

MotionSamples plan(const MotionSpec& spec, double fps, std::optional<double> duration) {
    ExportSettings settings;
    settings.fps = fps;
    settings.duration = duration;
    MotionSamples samples;
    std::vector<std::string> warnings;
    EXPECT_EQ(planMotionSamples(spec, settings, samples, warnings), std::nullopt);
    EXPECT_TRUE(warnings.empty());
    return samples;
}

TEST(MotionSamplePlan, EndsExactlyAtTheEndTime) {
    const MotionSpec spec = loadShipped("default.json").motion;
    MotionSamples s = plan(spec, 60.0, std::nullopt);  // 4 s: 240 x 1/60, whole
    EXPECT_EQ(s.count, 241);
    EXPECT_EQ(s.time(0), 0.0);
    EXPECT_EQ(s.time(1), 1.0 / 60.0);
    EXPECT_EQ(s.time(240), 4.0);
    EXPECT_EQ(s.parameter(240), 1.0);
    s = plan(spec, 60.0, 0.1);  // 6 x 1/60 = 0.1 to rounding: whole
    EXPECT_EQ(s.count, 7);
    EXPECT_EQ(s.time(6), 0.1);
    s = plan(spec, 3.0, 1.9);  // 0, 1/3, ..., 5/3, then 1.9
    EXPECT_EQ(s.count, 7);
    EXPECT_EQ(s.time(5), 5.0 / 3.0);
    EXPECT_EQ(s.time(6), 1.9);
    s = plan(spec, 1.0, 0.001);  // shorter than one interval: both ends
    EXPECT_EQ(s.count, 2);
    EXPECT_EQ(s.time(1), 0.001);
}

TEST(MotionSamplePlan, AnEndTooCloseForAFloatReplacesTheLastSample) {
    const MotionSpec spec = loadShipped("default.json").motion;
    // 1000.00001 s at 10 per second: the sample at 1000 s and the end are one float.
    ASSERT_EQ(static_cast<float>(1000.00001), static_cast<float>(1000.0));
    const MotionSamples s = plan(spec, 10.0, 1000.00001);
    EXPECT_EQ(s.count, 10001);
    EXPECT_EQ(s.time(9999), 999.9);
    EXPECT_EQ(s.time(10000), 1000.00001);
    // The same motion one float further: both kept.
    const MotionSamples t = plan(spec, 10.0, 1000.0001);
    EXPECT_EQ(t.count, 10002);
    EXPECT_EQ(t.time(10000), 1000.0);
}

BugKeys keysOf(long long steps, double fps, double stepsPerSecond = 60.0) {
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.steps = steps;
    settings.fps = fps;
    settings.stepsPerSecond = stepsPerSecond;
    return planBugKeys(settings);
}

TEST(BugKeyPlan, EveryRoundedStepsPerFrameAndTheLastStep) {
    BugKeys k = keysOf(100, 20.0);  // every 3 steps
    EXPECT_EQ(k.every, 3);
    EXPECT_EQ(k.count, 35);
    EXPECT_EQ(k.step(33), 99);
    EXPECT_EQ(k.step(34), 100);
    EXPECT_EQ(k.time(34), 100.0 / 60.0);
    k = keysOf(99, 20.0);  // 99 is a key already
    EXPECT_EQ(k.count, 34);
    EXPECT_EQ(k.step(33), 99);
    k = keysOf(10, 1000.0);  // faster than the steps: every step
    EXPECT_EQ(k.every, 1);
    EXPECT_EQ(k.count, 11);
    k = keysOf(0, 60.0);
    EXPECT_EQ(k.count, 1);
    EXPECT_EQ(k.step(0), 0);
    k = keysOf(5, 1.0);  // fewer steps than one interval: both ends
    EXPECT_EQ(k.every, 60);
    EXPECT_EQ(k.count, 2);
    EXPECT_EQ(k.step(1), 5);
    // The duration sets the steps: 2.5 s at 60 steps per second.
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.duration = 2.5;
    EXPECT_EQ(planBugKeys(settings).steps, 150);
    settings.duration.reset();
    EXPECT_EQ(planBugKeys(settings).steps, kDefaultExportSteps);
}

TEST(BugKeyPlan, ALastStepTooCloseForAFloatReplacesTheLastKey) {
    // A key every 1000 steps at 1000 steps per second; the last step 1 ms after the key at
    // 1,000,000 s, which a float cannot tell apart.
    ASSERT_EQ(static_cast<float>(1000000.001), static_cast<float>(1000000.0));
    const BugKeys k = keysOf(1'000'000'001, 1.0, 1000.0);
    EXPECT_EQ(k.every, 1000);
    EXPECT_EQ(k.count, 1'000'001);
    EXPECT_EQ(k.step(999'999), 999'999'000);
    EXPECT_EQ(k.step(1'000'000), 1'000'000'001);
}

TEST(Hemisphere, KeepsConsecutiveRotationsWithin90DegreesOfEachOther) {
    HemisphereKeeper keeper;
    const Quat a = glm::angleAxis(3.0, Vec3(0, 0, 1));
    const Quat b = glm::angleAxis(-3.0, Vec3(0, 0, 1));  // the same turn the other way round
    const Quat first = keeper.next(a);
    EXPECT_EQ(first, a);
    const Quat second = keeper.next(b);
    EXPECT_GE(glm::dot(first, second), 0.0);
    EXPECT_EQ(second, -b);
}

}  // namespace
}  // namespace motionlab::test
