// analyze: the figures of the baked motion (path length, rotation, speeds, jumps) and its
// speed profile, as one JSON object.
#include "commands.h"

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "cli.h"
#include "motion/analysis.h"
#include "motion/limits.h"
#include "motion/motion.h"
#include "motion/polyscrew.h"
#include "motion/subdivision.h"
#include "motion_options.h"
#include "output.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// One line of analyze's output: "name":value,
void appendField(std::string& text, std::string_view name, double value) {
    text += '"';
    text += name;
    text += "\":";
    appendNumber(text, value);
    text += ",\n";
}

int runAnalyze(const Arguments& args, std::ostream& out, std::ostream& err) {
    const long long samples = integerOption(args, "samples", 101, 1, kMaxProfileSamples);
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec || !withinLimits(args, *spec, err)) return kExitUsage;
    Motion motion;
    motion.update(*spec);
    const Polyscrew& path = motion.path();
    const MotionAnalysis a = analyzeMotion(path);
    std::vector<double> linear(static_cast<std::size_t>(samples));
    std::vector<double> angular(linear.size());
    speedProfile(path, linear, angular);

    // What was applied: "polyscrew" subdivides nothing, so it has no levels and no s.
    const SubdivisionSettings& settings = motion.settings();
    const bool subdivides = settings.scheme != Scheme::Polyscrew;
    std::string text;
    text.reserve(linear.size() * 80 + 1024);
    text += "{\"scheme\":";
    appendString(text, schemeName(settings.scheme));
    text += ",\n\"levels\":" + std::to_string(subdivides ? settings.levels : 0) + ",\n\"s\":";
    if (subdivides) {
        appendNumber(text, tweakParameter(settings));
    } else {
        text += "null";
    }
    text += ",\n\"interpolation\":";
    appendString(text, interpolationName(motion.interpolation()));
    text += ",\n\"closed\":";
    text += motion.closed() ? "true" : "false";
    text += ",\n\"key_poses\":" + std::to_string(motion.keyPoses().size());
    text += ",\n\"refined_poses\":" + std::to_string(motion.refinedPoses().size());
    text += ",\n\"segments\":" + std::to_string(a.segments) + ",\n";
    appendField(text, "path_length", a.pathLength);
    appendField(text, "total_rotation", a.totalRotation);
    appendField(text, "max_speed", a.maxSpeed);
    appendField(text, "max_angular_speed", a.maxAngularSpeed);
    appendField(text, "max_linear_velocity_jump", a.maxLinearVelocityJump);
    appendField(text, "max_linear_velocity_jump_u", a.maxLinearVelocityJumpU);
    appendField(text, "max_angular_velocity_jump", a.maxAngularVelocityJump);
    appendField(text, "max_angular_velocity_jump_u", a.maxAngularVelocityJumpU);
    appendField(text, "max_linear_acceleration_jump", a.maxLinearAccelerationJump);
    appendField(text, "max_linear_acceleration_jump_u", a.maxLinearAccelerationJumpU);
    text += "\"speed_profile\":[";
    for (std::size_t i = 0; i < linear.size(); ++i) {
        // The u of speedProfile's sample i.
        const double u = linear.size() == 1
                             ? 0.0
                             : static_cast<double>(i) / static_cast<double>(linear.size() - 1);
        text += i == 0 ? "\n" : ",\n";
        text += "{\"u\":";
        appendNumber(text, u);
        text += ",\"linear\":";
        appendNumber(text, linear[i]);
        text += ",\"angular\":";
        appendNumber(text, angular[i]);
        text += '}';
    }
    text += "\n]}\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "output: one JSON object. Rates are per unit of the motion parameter u in [0, 1] (units of\n"
    "length per u, radians per u). Jumps are measured at each refined pose (every one of a\n"
    "closed loop, the inner ones of an open motion) from the exact one-sided derivatives of the\n"
    "segments on either side.\n"
    "  scheme                 the scheme applied\n"
    "  levels                 the levels applied (0 for polyscrew)\n"
    "  s                      the J-spline parameter applied: 0 fourpoint, 0.5 jarek, 1 bspline,\n"
    "                         the preset's s for jspline; null for polyscrew\n"
    "  interpolation          \"screw\" or \"decoupled\"\n"
    "  closed                 true for a closed loop\n"
    "  key_poses              number of key poses\n"
    "  refined_poses          number of poses after subdivision\n"
    "  segments               number of segments joining the refined poses\n"
    "  path_length            length of the path of the object's origin\n"
    "  total_rotation         sum of the segments' rotation angles, radians\n"
    "  max_speed              largest speed of the origin, |dO/du|\n"
    "  max_angular_speed      largest angular speed, radians per u\n"
    "  max_linear_velocity_jump        largest |right - left| of dO/du across a refined pose\n"
    "  max_linear_velocity_jump_u      the u of that pose (0 when there is no inner pose)\n"
    "  max_angular_velocity_jump       the same for the angular velocity\n"
    "  max_angular_velocity_jump_u     its u\n"
    "  max_linear_acceleration_jump    the same for d2O/du2 (always 0 for decoupled, whose\n"
    "                                  origin moves on straight lines)\n"
    "  max_linear_acceleration_jump_u  its u\n"
    "  speed_profile          N samples {\"u\",\"linear\",\"angular\"} at u = i/(N-1): |dO/du| "
    "and\n"
    "                         the angular speed; at a refined pose, those of the segment that\n"
    "                         starts there\n";

}  // namespace

Command analyzeCommand() {
    return {
        .name = "analyze",
        .summary =
            "print path length, total rotation, velocity and acceleration jumps and a speed "
            "profile",
        .options = withSubdivisionOptions(
            {{"samples", "N", "samples of the speed profile, 1 to 1000000 (default 101)"}}),
        .handler = runAnalyze,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
