// [SECTION] Commands
// [SECTION] simulate
// [SECTION] Help
#include "cli.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>
#include <ostream>
#include <string_view>
#include <vector>

#include "arguments.h"
#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "motion/analysis.h"
#include "motion/motion.h"
#include "motion/polyscrew.h"
#include "motion/subdivision.h"
#include "motion_options.h"
#include "output.h"
#include "preset/preset.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// [SECTION] Commands

int evalCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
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

int screwsCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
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

int refineCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec) return kExitUsage;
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

// One line of analyze's output: "name":value,
void appendField(std::string& text, std::string_view name, double value) {
    text += '"';
    text += name;
    text += "\":";
    appendNumber(text, value);
    text += ",\n";
}

int analyzeCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const long long samples = integerOption(args, "samples", 101, 1, 1'000'000);
    const SubdivisionOverrides overrides = readOverrides(args);
    const std::optional<MotionSpec> spec = loadMotion(args, overrides, err);
    if (!spec) return kExitUsage;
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

// ", 3 bugs (1 controlled, 2 sumo), a ring of radius 15, 2 trees": what validate says of a bug
// world.
std::string describeBugs(const BugWorldSpec& bugs) {
    std::string text = std::to_string(bugs.bugs.size());
    text += bugs.bugs.size() == 1 ? " bug" : " bugs";
    std::string kinds;
    for (const Behavior behavior : kBehaviors) {
        const auto count = std::count_if(bugs.bugs.begin(), bugs.bugs.end(),
                                         [&](const BugSpec& b) { return b.behavior == behavior; });
        if (count == 0) continue;
        kinds += kinds.empty() ? "" : ", ";
        kinds += std::to_string(count);
        kinds += ' ';
        kinds += behaviorName(behavior);
    }
    if (!kinds.empty()) {
        text += " (";
        text += kinds;
        text += ')';
    }
    if (bugs.ring) {
        text += ", a ring of radius ";
        appendNumber(text, bugs.ring->radius);
    }
    text += ", ";
    text += std::to_string(bugs.trees.size());
    text += bugs.trees.size() == 1 ? " tree" : " trees";
    return text;
}

int validateCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->hasMotion()) {
        std::string text = args.preset;
        text += ": valid, no motion, ";
        text += describeBugs(preset->bugs.value());
        text += '\n';
        return write(out, err, text) ? kExitOk : kExitFailure;
    }
    const MotionSpec& m = preset->motion;
    const SubdivisionSettings& settings = m.subdivision;
    std::string scheme(schemeName(settings.scheme));
    if (settings.scheme == Scheme::JSpline) {
        scheme += " (s ";
        appendNumber(scheme, settings.s);
        scheme += ')';
    }
    if (settings.scheme != Scheme::Polyscrew)
        scheme += ", " + std::to_string(settings.levels) + " levels";
    std::string text = args.preset + ": valid, " + std::to_string(m.keyPoses.size()) +
                       " key poses, " + (m.closed ? "closed" : "open") + ", " +
                       std::string(interpolationName(m.interpolation)) + ", " + scheme;
    if (preset->bugs) {
        text += "; and ";
        text += describeBugs(*preset->bugs);
    }
    text += "\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

// [SECTION] simulate

// One JSON Lines record of the world's state: every bug, its feet in world coordinates.
void appendWorldState(ChunkedOutput& output, const BugWorld& world) {
    std::string& text = output.text;
    text += "{\"step\":";
    text += std::to_string(world.step);
    text += ",\"bugs\":[";
    const auto legs = static_cast<std::size_t>(world.legsPerBug);
    for (std::size_t i = 0; i < world.bugCount(); ++i) {
        const BugBody& b = world.bodies[i];
        text += i == 0 ? "{\"id\":" : ",{\"id\":";
        text += std::to_string(i);
        const std::pair<const char*, double> fields[] = {
            {",\"x\":", b.x},   {",\"y\":", b.y},   {",\"heading\":", b.heading},
            {",\"vx\":", b.vx}, {",\"vy\":", b.vy}, {",\"omega\":", b.omega}};
        for (const auto& [name, value] : fields) {
            text += name;
            appendNumber(text, value);
        }
        text += world.outStep[i] >= 0 ? ",\"out\":true,\"feet\":[" : ",\"out\":false,\"feet\":[";
        for (std::size_t k = 0; k < legs; ++k) {
            const Foot& f = world.feet[i * legs + k];
            text += k == 0 ? "{\"x\":" : ",{\"x\":";
            appendNumber(text, f.x);
            text += ",\"y\":";
            appendNumber(text, f.y);
            text += ",\"z\":";
            appendNumber(text, f.z);
            text += f.state == FootState::ToeDown ? ",\"down\":true}" : ",\"down\":false}";
        }
        text += "]}";
        output.pass();
    }
    text += "]}\n";
}

// The last line: steps, the bugs that are out (in the order they left, ties by id), the winner
// of the match (null while there is none) and the state hash.
void appendSummary(std::string& text, const BugWorld& world) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < world.bugCount(); ++i)
        if (world.outStep[i] >= 0) out.push_back(i);
    std::stable_sort(out.begin(), out.end(), [&](std::size_t a, std::size_t b) {
        return world.outStep[a] < world.outStep[b];
    });
    text += "{\"summary\":{\"steps\":";
    text += std::to_string(world.step);
    text += ",\"out\":[";
    for (std::size_t k = 0; k < out.size(); ++k) {
        if (k > 0) text += ',';
        text += std::to_string(out[k]);
    }
    text += "],\"winner\":";
    if (world.match.winner == MatchWinner::None) {
        text += "null";
    } else {
        appendString(text, matchWinnerName(world.match.winner));
    }
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(stateHash(world)));
    text += ",\"state_hash\":\"";
    text += hash;
    text += "\"}}\n";
}

int simulateCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    if (!hasOption(args, "steps")) throw UsageError("--steps N is required");
    const long long steps = integerOption(args, "steps", 0, 0, 1'000'000'000);
    const long long every = integerOption(args, "every", 1, 0, 1'000'000'000);
    const int threads = static_cast<int>(integerOption(args, "threads", 0, 1, 64));
    const std::optional<long long> bugs =
        hasOption(args, "bugs")
            ? std::optional<long long>(
                  integerOption(args, "bugs", 0, 0, static_cast<long long>(bug_limits::kMaxBugs)))
            : std::nullopt;
    std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->bugs) {
        err << "error: " << args.preset << ": has no bugs section; simulate needs a bug world\n";
        return kExitUsage;
    }
    BugWorldSpec spec = std::move(*preset->bugs);
    if (bugs) {
        spec = randomWorldSpec(spec, static_cast<std::size_t>(*bugs), spec.seed);
        if (const std::optional<FieldError> error = validate(spec)) {
            err << "error: --bugs: the random world does not fit the preset's parameters: "
                << error->toString() << '\n';
            return kExitUsage;
        }
    }
    BugWorld world = makeWorld(spec);
    const BugParams params = spec.params();
    StepOptions options;
    options.threads = threads;

    ChunkedOutput output(out);
    for (long long k = 0;; ++k) {
        if (every > 0 && k % every == 0) appendWorldState(output, world);
        if (!output.pass() || k == steps) break;
        if (const std::optional<FieldError> error = stepWorld(world, params, options)) {
            err << "error: " << error->toString() << '\n';  // cannot happen for a valid preset
            return kExitFailure;
        }
    }
    appendSummary(output.text, world);
    return output.finish(err) ? kExitOk : kExitFailure;
}

// [SECTION] Help

constexpr std::string_view kEvalDetails =
    "The motion is the preset's scheme (or --scheme) applied to its key poses: the polyscrew\n"
    "through the refined poses (docs/subdivision.md).\n\n"
    "output (json): {\"samples\":[{\"u\":u,\"position\":[x,y,z],\"rotation\":[x,y,z,w]}, ...]}\n"
    "output (csv):  the header u,px,py,pz,qx,qy,qz,qw, then one line per sample.\n"
    "Consecutive quaternions are kept on one hemisphere (q and -q are the same rotation).\n";

constexpr std::string_view kScrewsDetails =
    "Without --refined: the screws between consecutive key poses (the polyscrew of the key\n"
    "poses, whatever the preset's scheme). With --refined: the screws between consecutive\n"
    "refined poses of the scheme, the segments that eval samples.\n\n"
    "output: {\"segments\":[{\"from\":i,\"to\":j,\"axis_point\":[x,y,z],"
    "\"axis_direction\":[x,y,z],\n"
    "         \"angle\":radians,\"distance\":d}, ...]}, one per segment; from and to index the\n"
    "         key poses (or the refined poses), axis_point is the axis point nearest the world\n"
    "         origin, distance the translation along the axis.\n";

constexpr std::string_view kRefineDetails =
    "output: {\"poses\":[{\"position\":[x,y,z],\"rotation\":[x,y,z,w]}, ...]}, the refined poses\n"
    "in order: N = m * 2^levels for a closed loop of m key poses, (m - 1) * 2^levels + 1 for an\n"
    "open motion, the key poses themselves for polyscrew or 0 levels. Refined pose i is reached\n"
    "at u = i/N (closed) or i/(N - 1) (open). Consecutive quaternions are kept on one\n"
    "hemisphere.\n";

constexpr std::string_view kAnalyzeDetails =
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

constexpr std::string_view kSimulateDetails =
    "Steps the preset's bug world (its bugs section, docs/bugs.md) N times by its dt and prints\n"
    "JSON Lines: the state at step 0 and every K steps after, then a summary line.\n\n"
    "output: "
    "{\"step\":k,\"bugs\":[{\"id\":i,\"x\":..,\"y\":..,\"heading\":..,\"vx\":..,\"vy\":..,\n"
    "         \"omega\":..,\"out\":false,\"feet\":[{\"x\":..,\"y\":..,\"z\":..,\"down\":true}, "
    "...]}, ...]}\n"
    "        {\"summary\":{\"steps\":N,\"out\":[ids],\"winner\":\"user\"|\"sumo\"|\"draw\"|null,\n"
    "         \"state_hash\":\"<16 hex digits>\"}}\n"
    "World coordinates, z up; heading in radians, velocities per frame. out lists the bugs that\n"
    "left the ring, in the order they left; winner is null while no match has ended. The state\n"
    "hash (FNV-1a over the bits of the state) is the same for every run and thread count.\n"
    "--bugs N keeps the preset's world, parameters, seed and dt and replaces its bugs by N\n"
    "random ones (docs/bugs.md, \"Random worlds\"), for scale tests.\n";

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"eval", "sample the motion at N evenly spaced parameters u = i/(N-1)",
         withSubdivisionOptions(
             {{"samples", "N", "number of samples, 1 to 100000000 (default 101)"},
              {"format", "FORMAT", "json (default) or csv"}}),
         evalCommand, kEvalDetails},
        {"screws",
         "print the screw (axis, angle, distance) between consecutive key (or refined) poses",
         withSubdivisionOptions(
             {{"refined", "", "the screws between the refined poses instead of the key poses"}}),
         screwsCommand, kScrewsDetails},
        {"refine", "print the refined poses of the preset's subdivision scheme",
         withSubdivisionOptions({}), refineCommand, kRefineDetails},
        {"analyze",
         "print path length, total rotation, velocity and acceleration jumps and a speed profile",
         withSubdivisionOptions(
             {{"samples", "N", "samples of the speed profile, 1 to 1000000 (default 101)"}}),
         analyzeCommand, kAnalyzeDetails},
        {"validate",
         "check a preset; exit 0 when valid, 2 with the error otherwise",
         {},
         validateCommand},
        {"simulate",
         "step the preset's bug world and print its states as JSON Lines",
         {{"steps", "N", "steps to take, 0 to 1000000000 (required)"},
          {"every", "K", "print the state every K steps (default 1); 0: the summary only"},
          {"threads", "T", "threads to share the bugs between, 1 to 64 (default: every core)"},
          {"bugs", "N", "replace the preset's bugs by N random ones (seeded), 0 to 10000000"}},
         simulateCommand,
         kSimulateDetails},
    };
    return table;
}

void printToolHelp(std::ostream& s) {
    s << "usage: motionlab-cli COMMAND PRESET [OPTIONS]\n\n"
         "Key-pose motions through screws, smoothed by subdivision, and walking bugs (see\n"
         "README.md, docs/presets.md, docs/subdivision.md and docs/bugs.md).\n\n"
         "commands:\n";
    for (const Command& c : commands()) {
        s << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << '\n';
    }
    s << "\nRun 'motionlab-cli COMMAND --help' for a command's options.\n"
         "Numbers are written in the shortest form that reads back to the same double.\n"
         "Exit status: 0 success, 1 output could not be written, 2 bad arguments or invalid "
         "preset.\n";
}

}  // namespace

int run(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
    try {
        if (args.empty()) {
            printToolHelp(err);
            return kExitUsage;
        }
        if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
            printToolHelp(out);
            return kExitOk;
        }
        for (const Command& c : commands()) {
            if (args[0] != c.name) continue;
            try {
                const Arguments parsed = parseArguments(c, args.subspan(1));
                if (parsed.help) {
                    printCommandHelp(c, out);
                    return kExitOk;
                }
                return c.handler(parsed, out, err);
            } catch (const UsageError& e) {
                err << "motionlab-cli " << c.name << ": " << e.what() << "\n";
                printCommandHelp(c, err);
                return kExitUsage;
            }
        }
        err << "motionlab-cli: unknown command '" << args[0] << "'\n\n";
        printToolHelp(err);
        return kExitUsage;
    } catch (const std::exception& e) {
        err << "motionlab-cli: internal error: " << e.what() << '\n';
        return kExitFailure;
    }
}

}  // namespace motionlab::cli
