// eval: the motion sampled at N evenly spaced parameters, or at given times, as JSON or CSV.
#include "commands.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli.h"
#include "motion/limits.h"
#include "motion/motion.h"
#include "motion/timing.h"
#include "motion_options.h"
#include "output.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

constexpr double kDefaultDuration = 4.0;  // the editor's default playback duration

// --times T1,T2,...: finite numbers from 0 to kMaxKeyTime, in any order; nothing when the
// option is not given.
std::optional<std::vector<double>> timesOption(const Arguments& args) {
    const auto it = args.options.find("times");
    if (it == args.options.end()) return std::nullopt;
    const std::string& list = it->second;
    std::vector<double> times;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        double value = 0.0;
        const char* first = list.data() + begin;
        const char* last = list.data() + end;
        const auto [ptr, ec] = std::from_chars(first, last, value);
        if (first == last || ec != std::errc() || ptr != last || !std::isfinite(value) ||
            value < 0.0 || value > kMaxKeyTime)
            throw UsageError(
                "--times must be a comma-separated list of times in seconds from 0 "
                "to 1000000, got '" +
                list + "'");
        times.push_back(value);
        if (end == list.size()) break;
        begin = end + 1;
    }
    return times;
}

int runEval(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<std::vector<double>> times = timesOption(args);
    if (times && hasOption(args, "samples"))
        throw UsageError("--samples and --times exclude each other");
    const long long samples = times ? static_cast<long long>(times->size())
                                    : integerOption(args, "samples", 101, 1, kMaxEvalSamples);
    const std::optional<double> duration = numberOption(args, "duration", 0.1, kMaxKeyTime);
    if (duration && !times) throw UsageError("--duration is used only with --times");
    const std::string format = choiceOption(args, "format", "json", {"json", "csv"});
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec || !withinLimits(args, *spec, err)) return kExitUsage;
    Motion motion;
    motion.update(*spec);
    TimingMap timing;
    if (times) {
        timing.assign(*spec, duration.value_or(kDefaultDuration));
        if (duration && timing.timed())
            err << "warning: --duration is ignored: the key poses have times\n";
    }

    ChunkedOutput output(out);
    std::string& text = output.text;
    if (format == "csv") {
        text += times ? "time,u,px,py,pz,qx,qy,qz,qw\n" : "u,px,py,pz,qx,qy,qz,qw\n";
    } else {
        text += "{\"samples\":[";
    }
    HemisphereKeeper hemisphere;
    for (long long i = 0; i < samples; ++i) {
        if (!output.pass()) break;
        const double time = times ? (*times)[static_cast<std::size_t>(i)] : 0.0;
        const double u =
            times
                ? timing.parameter(time)
                : (samples == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(samples - 1));
        const Pose pose = motion.evaluate(u);
        const Quat q = hemisphere.next(pose);
        if (format == "csv") {
            if (times) {
                appendNumber(text, time);
                text += ',';
            }
            appendNumber(text, u);
            for (double x : {pose.O.x, pose.O.y, pose.O.z, q.x, q.y, q.z, q.w}) {
                text += ',';
                appendNumber(text, x);
            }
            text += '\n';
        } else {
            text += i == 0 ? "\n" : ",\n";
            if (times) {
                text += "{\"time\":";
                appendNumber(text, time);
                text += ",\"u\":";
            } else {
                text += "{\"u\":";
            }
            appendNumber(text, u);
            text += ",\"position\":";
            appendVec3(text, pose.O);
            text += ",\"rotation\":";
            appendQuat(text, q);
            text += '}';
        }
    }
    if (format == "json") text += "\n]}\n";
    return output.finish(err) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "The motion is the preset's scheme (or --scheme) applied to its key poses: the polyscrew\n"
    "through the refined poses (docs/subdivision.md).\n\n"
    "output (json): {\"samples\":[{\"u\":u,\"position\":[x,y,z],\"rotation\":[x,y,z,w]}, ...]}\n"
    "output (csv):  the header u,px,py,pz,qx,qy,qz,qw, then one line per sample.\n"
    "Consecutive quaternions are kept on one hemisphere (q and -q are the same rotation).\n\n"
    "With --times, each sample is at a time in seconds, mapped to u by the key poses' times\n"
    "(docs/presets.md; without them, u = time / duration) and printed first: \"time\":t before\n"
    "\"u\" in JSON, a first column time in CSV.\n";

}  // namespace

Command evalCommand() {
    return {
        .name = "eval",
        .summary = "sample the motion at N evenly spaced parameters u = i/(N-1), or at times",
        .options = withSubdivisionOptions(
            {{"samples", "N", "number of samples, 1 to 100000000 (default 101)"},
             {"times", "T1,T2,..", "sample at these times in seconds (0 to 1000000) instead"},
             {"duration", "SECONDS",
              "with --times, the duration of a motion without key times (default 4)"},
             {"format", "FORMAT", "json (default) or csv"}}),
        .handler = runEval,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
