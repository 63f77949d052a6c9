// refine: the refined poses of the preset's subdivision scheme.
#include "commands.h"

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli.h"
#include "motion/motion.h"
#include "motion_options.h"
#include "output.h"

namespace motionlab::cli {

namespace {

int runRefine(const Arguments& args, std::ostream& out, std::ostream& err) {
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec || !withinLimits(args, *spec, err)) return kExitUsage;
    Motion motion;
    motion.update(*spec);
    const std::vector<Pose>& poses = motion.refinedPoses();
    std::string text;
    text.reserve(poses.size() * 140 + 32);
    text += "{\"poses\":[";
    HemisphereKeeper hemisphere;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        text += i == 0 ? "\n" : ",\n";
        text += "{\"position\":";
        appendVec3(text, poses[i].O);
        text += ",\"rotation\":";
        appendQuat(text, hemisphere.next(poses[i]));
        text += '}';
    }
    text += "\n]}\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "output: {\"poses\":[{\"position\":[x,y,z],\"rotation\":[x,y,z,w]}, ...]}, the refined poses\n"
    "in order: N = m * 2^levels for a closed loop of m key poses, (m - 1) * 2^levels + 1 for an\n"
    "open motion, the key poses themselves for polyscrew or 0 levels. Refined pose i is reached\n"
    "at u = i/N (closed) or i/(N - 1) (open). Consecutive quaternions are kept on one\n"
    "hemisphere.\n";

}  // namespace

Command refineCommand() {
    return {
        .name = "refine",
        .summary = "print the refined poses of the preset's subdivision scheme",
        .options = withSubdivisionOptions({}),
        .handler = runRefine,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
