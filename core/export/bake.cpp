#include "export/bake.h"

#include <algorithm>
#include <cmath>

#include "text/format.h"

namespace motionlab {

std::optional<FieldError> planMotionSamples(const MotionSpec& spec, const ExportSettings& settings,
                                            MotionSamples& samples,
                                            std::vector<std::string>& warnings) {
    samples.timing.assign(spec, settings.duration.value_or(kDefaultPlaybackDuration));
    if (settings.duration && samples.timing.timed())
        warnings.push_back("duration is ignored: the key poses have times");
    samples.fps = settings.fps;
    samples.end = samples.timing.endTime();
    const double span = samples.end * samples.fps;
    if (!(span < static_cast<double>(kMaxExportSamples)))
        return FieldError{"fps", "the motion's " + text::formatNumber(samples.end) + " s at " +
                                     text::formatNumber(samples.fps) +
                                     " samples per second are over " + "the limit of " +
                                     std::to_string(kMaxExportSamples) +
                                     " samples of one export; lower the fps or the duration"};
    // Whole when end x fps is an integer to rounding: the last regular sample is the end.
    const double nearest = std::round(span);
    const bool whole = std::abs(span - nearest) <= 1e-9 * std::max(1.0, span);
    const auto last = static_cast<long long>(whole ? nearest : std::floor(span));
    samples.count = last + 1;
    if (!whole) {
        // The end time as one more sample, unless a float cannot tell it from the last regular
        // one, which it then replaces.
        const double previous = static_cast<double>(last) / samples.fps;
        if (static_cast<float>(samples.end) > static_cast<float>(previous) || last == 0)
            ++samples.count;
    }
    samples.count = std::max(samples.count, 2LL);
    return std::nullopt;
}

BugKeys planBugKeys(const ExportSettings& settings) {
    BugKeys keys;
    keys.stepsPerSecond = settings.stepsPerSecond;
    keys.steps = settings.steps      ? *settings.steps
                 : settings.duration ? std::llround(*settings.duration * settings.stepsPerSecond)
                                     : kDefaultExportSteps;
    keys.every = std::max(1LL, std::llround(settings.stepsPerSecond / settings.fps));
    keys.count = keys.steps / keys.every + 1;
    if (keys.steps % keys.every != 0) {
        // The last step as one more key, unless a float cannot tell its time from the last
        // regular key's, which it then replaces.
        const double previous =
            static_cast<double>((keys.steps / keys.every) * keys.every) / keys.stepsPerSecond;
        const double end = static_cast<double>(keys.steps) / keys.stepsPerSecond;
        if (static_cast<float>(end) > static_cast<float>(previous) || keys.count == 1) ++keys.count;
    }
    return keys;
}

}  // namespace motionlab
