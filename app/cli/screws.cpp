// screws: the screw (axis, angle, distance) between consecutive key poses, or refined poses.
#include "commands.h"

#include <optional>
#include <ostream>
#include <string>

#include "cli.h"
#include "motion/motion.h"
#include "motion/polyscrew.h"
#include "motion/screw.h"
#include "motion_options.h"
#include "output.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

int runScrews(const Arguments& args, std::ostream& out, std::ostream& err) {
    const bool refined = hasOption(args, "refined");
    const SubdivisionOverrides overrides = readOverrides(args);
    if (overrides.any() && !refined) {
        throw UsageError(
            "--scheme, --levels and --s apply only with --refined; without it the screws "
            "between the key poses are printed");
    }
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec) return kExitUsage;
    MotionSpec keyPoseSpec = *spec;
    // Without --refined: the screws between the key poses, the polyscrew of the key poses.
    if (!refined) keyPoseSpec.subdivision.scheme = Scheme::Polyscrew;
    if (!withinLimits(args, keyPoseSpec, err)) return kExitUsage;
    Motion motion;
    motion.update(keyPoseSpec);
    const Polyscrew& path = motion.path();
    std::string text = "{\"segments\":[";
    const int n = path.keyPoseCount();
    for (int k = 0; k < path.segmentCount(); ++k) {
        const Screw& s = path.screw(k);
        text += k == 0 ? "\n" : ",\n";
        text += "{\"from\":" + std::to_string(k) + ",\"to\":" + std::to_string((k + 1) % n);
        text += ",\"axis_point\":";
        appendVec3(text, s.axisPoint);
        text += ",\"axis_direction\":";
        appendVec3(text, s.axisDirection);
        text += ",\"angle\":";
        appendNumber(text, s.angle);
        text += ",\"distance\":";
        appendNumber(text, s.distance);
        text += '}';
    }
    text += "\n]}\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "Without --refined: the screws between consecutive key poses (the polyscrew of the key\n"
    "poses, whatever the preset's scheme). With --refined: the screws between consecutive\n"
    "refined poses of the scheme, the segments that eval samples.\n\n"
    "output: {\"segments\":[{\"from\":i,\"to\":j,\"axis_point\":[x,y,z],"
    "\"axis_direction\":[x,y,z],\n"
    "         \"angle\":radians,\"distance\":d}, ...]}, one per segment; from and to index the\n"
    "         key poses (or the refined poses), axis_point is the axis point nearest the world\n"
    "         origin, distance the translation along the axis.\n";

}  // namespace

Command screwsCommand() {
    return {
        .name = "screws",
        .summary =
            "print the screw (axis, angle, distance) between consecutive key (or refined) poses",
        .options = withSubdivisionOptions(
            {{"refined", "", "the screws between the refined poses instead of the key poses"}}),
        .handler = runScrews,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
