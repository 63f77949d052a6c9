// eval: the motion sampled at N evenly spaced parameters, as JSON or CSV.
#include "commands.h"

#include <optional>
#include <ostream>
#include <string>

#include "cli.h"
#include "motion/motion.h"
#include "motion_options.h"
#include "output.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

int runEval(const Arguments& args, std::ostream& out, std::ostream& err) {
    const long long samples = integerOption(args, "samples", 101, 1, 100'000'000);
    const std::string format = choiceOption(args, "format", "json", {"json", "csv"});
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec) return kExitUsage;
    Motion motion;
    motion.update(*spec);

    ChunkedOutput output(out);
    std::string& text = output.text;
    text += format == "csv" ? "u,px,py,pz,qx,qy,qz,qw\n" : "{\"samples\":[";
    HemisphereKeeper hemisphere;
    for (long long i = 0; i < samples; ++i) {
        if (!output.pass()) break;
        const double u =
            samples == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(samples - 1);
        const Pose pose = motion.evaluate(u);
        const Quat q = hemisphere.next(pose);
        if (format == "csv") {
            appendNumber(text, u);
            for (double x : {pose.O.x, pose.O.y, pose.O.z, q.x, q.y, q.z, q.w}) {
                text += ',';
                appendNumber(text, x);
            }
            text += '\n';
        } else {
            text += i == 0 ? "\n" : ",\n";
            text += "{\"u\":";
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
    "Consecutive quaternions are kept on one hemisphere (q and -q are the same rotation).\n";

}  // namespace

Command evalCommand() {
    return {
        .name = "eval",
        .summary = "sample the motion at N evenly spaced parameters u = i/(N-1)",
        .options = withSubdivisionOptions(
            {{"samples", "N", "number of samples, 1 to 100000000 (default 101)"},
             {"format", "FORMAT", "json (default) or csv"}}),
        .handler = runEval,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
