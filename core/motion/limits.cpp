#include "motion/limits.h"

#include <cstdio>
#include <limits>
#include <string>

namespace motionlab {

std::size_t refinedPoseCount(std::size_t keyPoses, bool closed,
                             const SubdivisionSettings& settings) {
    if (keyPoses < 2 || settings.scheme == Scheme::Polyscrew || settings.levels <= 0)
        return keyPoses;
    constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
    if (settings.levels >= std::numeric_limits<std::size_t>::digits) return kMax;
    const std::size_t scale = std::size_t{1} << settings.levels;
    const std::size_t segments = closed ? keyPoses : keyPoses - 1;
    if (segments > (kMax - 1) / scale) return kMax;
    return segments * scale + (closed ? 0 : 1);
}

int highestLevelsWithinLimit(std::size_t keyPoses, bool closed,
                             const SubdivisionSettings& settings) {
    SubdivisionSettings lower = settings;
    for (; lower.levels > 0; --lower.levels)
        if (refinedPoseCount(keyPoses, closed, lower) <= kMaxRefinedPoses) return lower.levels;
    lower.levels = 0;
    return refinedPoseCount(keyPoses, closed, lower) <= kMaxRefinedPoses ? 0 : -1;
}

std::optional<FieldError> checkRefinedPoseLimit(const MotionSpec& spec,
                                                std::string_view lowerWith) {
    const std::size_t m = spec.keyPoses.size();
    const SubdivisionSettings& settings = spec.subdivision;
    const std::size_t count = refinedPoseCount(m, spec.closed, settings);
    if (count <= kMaxRefinedPoses) return std::nullopt;
    char memory[32];
    std::snprintf(memory, sizeof memory, "%.1f GB",
                  static_cast<double>(kMaxRefinedPoses * kRefinedPoseBytes) * 1e-9);
    const std::string limit =
        "more than the limit of " + std::to_string(kMaxRefinedPoses) + " (about " + memory + ")";
    const int fits = highestLevelsWithinLimit(m, spec.closed, settings);
    if (fits < 0)
        return FieldError{"keyposes", std::to_string(m) + " key poses are " + limit +
                                          " of refined poses; use fewer key poses"};
    return FieldError{
        "levels", std::to_string(m) + " key poses (" + (spec.closed ? "closed" : "open") + ") at " +
                      std::to_string(settings.levels) + " levels ask for " + std::to_string(count) +
                      " refined poses, " + limit + "; lower " + std::string(lowerWith) + " to " +
                      std::to_string(fits) + " or fewer"};
}

}  // namespace motionlab
