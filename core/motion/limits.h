// What one command or the editor builds at most: the limits that keep a valid preset (at most
// 64 MiB, docs/presets.md) from asking for gigabytes. Each is checked before anything is
// allocated, and its error names the limit, the figure the input asks for and what lowers it.
// The bug world's counts are in bugs/spec.h (bug_limits::kMaxBugs and the others).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "motion/spec.h"
#include "text/field_error.h"

namespace motionlab {

// Refined poses of one baked motion: 2^21 = 2,097,152. A refined pose costs about 500 bytes
// while it is built and sampled (the pose, two workspace copies, the screw and the path's copy;
// measured with motionlab-cli analyze), so the limit is about 1 GB: 8,192 open key poses at
// 8 levels, 131,072 at 4.
inline constexpr std::size_t kMaxRefinedPoses = std::size_t{1} << 21;
inline constexpr std::size_t kRefinedPoseBytes = 500;
// Samples of one eval (streamed: no memory grows with them) and of analyze's speed profile
// (16 bytes each, 16 MB at the limit).
inline constexpr long long kMaxEvalSamples = 100'000'000;
inline constexpr long long kMaxProfileSamples = 1'000'000;
// Voxels of one swept volume, for the coming sweeps: 2^27 = 134,217,728 (512^3), 128 MiB at a
// byte each.
inline constexpr std::size_t kMaxSweepVoxels = std::size_t{1} << 27;

// The number of refined poses subdivide() produces from keyPoses key poses: the key poses
// themselves for Scheme::Polyscrew, 0 levels or fewer than two; otherwise m * 2^levels for a
// closed loop, (m - 1) * 2^levels + 1 for an open motion. Saturates at SIZE_MAX instead of
// overflowing, for any count and any levels (negative levels count as 0). O(1).
std::size_t refinedPoseCount(std::size_t keyPoses, bool closed,
                             const SubdivisionSettings& settings);

// The highest number of levels, at most settings.levels, at which the motion stays within
// kMaxRefinedPoses; -1 when even the key poses themselves are too many. O(levels).
int highestLevelsWithinLimit(std::size_t keyPoses, bool closed,
                             const SubdivisionSettings& settings);

// Whether baking the spec stays within kMaxRefinedPoses: nothing, or an error on "levels"
// (on "keyposes" when the key poses alone are too many) that names the limit, the figure asked
// for and the highest level that fits; lowerWith names what lowers it ("--levels", "the levels").
// O(1); allocates only for an error.
std::optional<FieldError> checkRefinedPoseLimit(const MotionSpec& spec, std::string_view lowerWith);

}  // namespace motionlab
