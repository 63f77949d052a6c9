// What an export samples (docs/export.md, "Sampling"): the times at which a motion is baked, the
// steps at which a bug world's state is recorded, the hemisphere of consecutive rotations, and
// the limits that keep an export within memory. Shared by the glTF and CSV writers.
// [SECTION] Limits
// [SECTION] Motion samples
// [SECTION] Bug keys
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bugs/make_world.h"
#include "bugs/step.h"
#include "bugs/world.h"
#include "drive/drive.h"
#include "export/export.h"
#include "math/pose.h"
#include "math/types.h"
#include "motion/motion.h"
#include "motion/timing.h"

namespace motionlab {

// [SECTION] Limits

// Baked samples of one motion export: 5,000,000. Below 2^23, so that every sample time k / fps
// of the export stays distinct once stored as a float (k x fps < 2^23 keeps the spacing above
// the float spacing); about 360 MB of doubles at the limit.
inline constexpr long long kMaxExportSamples = 5'000'000;
// Animated values of one bug-world export: keys x bugs x (7 + 3 legs) floats in glTF, keys x
// bugs x (10 + 4 legs) numbers in CSV: 50,000,000 (200 MB of floats).
inline constexpr long long kMaxExportValues = 50'000'000;
// How often the builders report progress: every this many samples, steps or rows.
inline constexpr long long kProgressInterval = 256;

// [SECTION] Motion samples

// The samples of a motion export: t_k = k / fps from 0 while below the end time, then one last
// sample exactly at the end time (k / fps itself when end x fps is whole). A last sample closer
// to the one before than a float can tell apart replaces it. u_k = timing.parameter(t_k).
struct MotionSamples {
    TimingMap timing;
    double fps = 60.0;
    double end = 1.0;
    long long count = 0;  // samples, t_0 = 0 to t_{count-1} = end

    double time(long long k) const { return k == count - 1 ? end : static_cast<double>(k) / fps; }
    double parameter(long long k) const { return timing.parameter(time(k)); }
};

// The sample plan of the spec's motion under settings (fps and duration; a duration with key
// times gives a warning), or an error naming the field when it exceeds kMaxExportSamples.
// settings must pass validate(). O(key poses).
std::optional<FieldError> planMotionSamples(const MotionSpec& spec, const ExportSettings& settings,
                                            MotionSamples& samples,
                                            std::vector<std::string>& warnings);

// [SECTION] Bug keys

// The steps of a bug-world export at which the state is recorded: every `every` =
// max(1, round(stepsPerSecond / fps)) steps from 0, plus the last step; step s at time
// s / stepsPerSecond.
struct BugKeys {
    long long steps = 0;  // steps simulated
    long long every = 1;
    long long count = 1;  // recorded states
    double stepsPerSecond = kBugStepsPerSecond;

    long long step(long long k) const { return k == count - 1 ? steps : k * every; }
    double time(long long k) const { return static_cast<double>(step(k)) / stepsPerSecond; }
};

// The key plan of settings (steps, or duration x stepsPerSecond, or kDefaultExportSteps).
// settings must pass validate(). O(1).
BugKeys planBugKeys(const ExportSettings& settings);

// Steps a world built from spec (valid) as motionlab-cli simulate does (makeDrive, applyDrive
// before every step, stepWorld) up to keys.steps, calling onKey(world, k) at every key k in
// order. progress (may be empty) gets the fraction of the steps every kProgressInterval steps;
// false stops it. Returns false when it stopped early: result.cancelled set when cancelled,
// result.error when a step failed (it cannot for a valid spec). Allocates nothing per step once the
// world's scratch has grown. Steps on one thread (the state is the same for every thread count):
// with OpenMP's threads spinning between steps, the writers' work at each key ran several times
// slower on two cores (a 1,000-bug CSV: 25 s against 3 s, docs/benchmarks.md, "Export").
template <class OnKey>
bool simulateBugKeys(const BugWorldSpec& spec, const BugKeys& keys, const ExportProgress& progress,
                     ExportResult& result, OnKey&& onKey) {
    BugWorld world = makeWorld(spec);
    const BugParams params = spec.params();
    const Drive drive = makeDrive(spec);
    StepOptions options;
    options.threads = 1;
    long long k = 0;
    for (long long s = 0;; ++s) {
        if (s == keys.step(k)) {
            onKey(static_cast<const BugWorld&>(world), k);
            if (++k == keys.count) return true;
        }
        if (progress && s % kProgressInterval == 0 &&
            !progress(static_cast<double>(s) / static_cast<double>(std::max(keys.steps, 1LL)))) {
            result.cancelled = true;
            return false;
        }
        applyDrive(drive, world, params.dt);
        if (const std::optional<FieldError> failed = stepWorld(world, params, options)) {
            result.error = failed->toString();
            return false;
        }
    }
}

}  // namespace motionlab
