#include "cli.h"

#include <charconv>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <ostream>
#include <string_view>
#include <vector>

#include "polyscrew.h"
#include "preset.h"
#include "quaternion.h"

namespace motionlab::cli {

namespace {

// [SECTION] Output

// Appends the shortest decimal form that reads back as the same double (at most 17
// significant digits). JSON has no NaN or infinity; they cannot come from a valid preset.
void appendNumber(std::string& s, double x) {
    if (!std::isfinite(x)) {
        s += "null";
        return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
    s.append(buffer, result.ptr);
}

void appendVec3(std::string& s, const Vec3& v) {
    s += '[';
    appendNumber(s, v.x);
    s += ',';
    appendNumber(s, v.y);
    s += ',';
    appendNumber(s, v.z);
    s += ']';
}

// glTF order [x, y, z, w].
void appendQuat(std::string& s, const Quat& q) {
    s += '[';
    appendNumber(s, q.x);
    s += ',';
    appendNumber(s, q.y);
    s += ',';
    appendNumber(s, q.z);
    s += ',';
    appendNumber(s, q.w);
    s += ']';
}

// [SECTION] Arguments

struct Command;

struct Arguments {
    std::string preset;
    std::map<std::string, std::string, std::less<>> options;
    bool help = false;
};

struct Option {
    std::string_view name;  // without the leading "--"
    std::string_view valueName;
    std::string_view help;
};

struct Command {
    std::string_view name;
    std::string_view summary;
    std::vector<Option> options;
    int (*handler)(const Arguments&, std::ostream& out, std::ostream& err);
};

class UsageError : public std::exception {
  public:
    explicit UsageError(std::string message) : message_(std::move(message)) {}
    const char* what() const noexcept override { return message_.c_str(); }

  private:
    std::string message_;
};

// Splits "PRESET --name value --flag=value" according to the command's options.
Arguments parseArguments(const Command& command, std::span<const std::string> args) {
    Arguments parsed;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--help" || arg == "-h") {
            parsed.help = true;
            continue;
        }
        if (arg.starts_with("--")) {
            std::string name = arg.substr(2);
            std::optional<std::string> value;
            if (const std::size_t eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name.resize(eq);
            }
            bool known = false;
            for (const Option& option : command.options)
                known = known || option.name == name;
            if (!known) {
                throw UsageError("unknown option --" + name + " for '" + std::string(command.name) +
                                 "'");
            }
            if (!value) {
                if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
                value = args[++i];
            }
            parsed.options[name] = *value;
            continue;
        }
        if (arg.starts_with("-") && arg != "-") throw UsageError("unknown option " + arg);
        if (!parsed.preset.empty()) throw UsageError("unexpected argument '" + arg + "'");
        parsed.preset = arg;
    }
    if (!parsed.help && parsed.preset.empty()) throw UsageError("missing PRESET argument");
    return parsed;
}

// A whole number in [lo, hi], or a usage error naming the option.
long long integerOption(const Arguments& args, std::string_view name, long long fallback,
                        long long lo, long long hi) {
    const auto it = args.options.find(name);
    if (it == args.options.end()) return fallback;
    const std::string& text = it->second;
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value < lo || value > hi) {
        throw UsageError("--" + std::string(name) + " must be a whole number from " +
                         std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + text + "'");
    }
    return value;
}

std::string choiceOption(const Arguments& args, std::string_view name, std::string fallback,
                         std::initializer_list<std::string_view> choices) {
    const auto it = args.options.find(name);
    if (it == args.options.end()) return fallback;
    for (std::string_view c : choices)
        if (it->second == c) return it->second;
    std::string list;
    for (std::string_view c : choices)
        list += (list.empty() ? "" : ", ") + std::string(c);
    throw UsageError("--" + std::string(name) + " must be one of " + list + ", got '" + it->second +
                     "'");
}

// Loads the preset, printing warnings; on failure prints the error and returns nothing.
std::optional<Preset> load(const Arguments& args, std::ostream& err) {
    PresetLoadResult result = loadPreset(args.preset);
    for (const PresetDiagnostic& w : result.warnings)
        err << "warning: " << w.toString() << '\n';
    if (!result.ok()) {
        err << "error: " << result.error->toString() << '\n';
        return std::nullopt;
    }
    return std::move(*result.preset);
}

Polyscrew buildMotion(const MotionSpec& motion) {
    const std::vector<Pose> poses = toPoses(motion.keyPoses);
    return Polyscrew(poses, motion.closed, motion.interpolation);
}

bool write(std::ostream& out, std::ostream& err, const std::string& text) {
    out << text;
    out.flush();
    if (!out) {
        err << "error: could not write the output\n";
        return false;
    }
    return true;
}

// [SECTION] Commands

int evalCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const long long samples = integerOption(args, "samples", 101, 1, 100'000'000);
    const std::string format = choiceOption(args, "format", "json", {"json", "csv"});
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    const Polyscrew motion = buildMotion(preset->motion);

    std::string text;
    text.reserve(static_cast<std::size_t>(samples) * 160 + 64);
    text += format == "csv" ? "u,px,py,pz,qx,qy,qz,qw\n" : "{\"samples\":[";
    Quat previous(1, 0, 0, 0);
    for (long long i = 0; i < samples; ++i) {
        const double u =
            samples == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(samples - 1);
        const Pose pose = motion.evaluate(u);
        Quat q = pose.rotation();
        // Keep consecutive quaternions on one hemisphere, so consumers that interpolate
        // samples linearly (glTF LINEAR) take the short way.
        if (i > 0 && glm::dot(q, previous) < 0.0) q = -q;
        previous = q;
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
    return write(out, err, text) ? kExitOk : kExitFailure;
}

int screwsCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    const Polyscrew motion = buildMotion(preset->motion);
    std::string text = "{\"segments\":[";
    const int n = motion.keyPoseCount();
    for (int k = 0; k < motion.segmentCount(); ++k) {
        const Screw& s = motion.screw(k);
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

int validateCommand(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    const MotionSpec& m = preset->motion;
    const std::string text = args.preset + ": valid, " + std::to_string(m.keyPoses.size()) +
                             " key poses, " + (m.closed ? "closed" : "open") + ", " +
                             (m.interpolation == Interpolation::Screw ? "screw" : "decoupled") +
                             "\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"eval",
         "sample the motion at N evenly spaced parameters u = i/(N-1)",
         {{"samples", "N", "number of samples, 1 to 100000000 (default 101)"},
          {"format", "FORMAT", "json (default) or csv"}},
         evalCommand},
        {"screws", "print the screw (axis, angle, distance) of every segment", {}, screwsCommand},
        {"validate",
         "check a preset; exit 0 when valid, 2 with the error otherwise",
         {},
         validateCommand},
    };
    return table;
}

void printToolHelp(std::ostream& s) {
    s << "usage: motionlab-cli COMMAND PRESET [OPTIONS]\n\n"
         "Key-pose motions through screws (see README.md and docs/presets.md).\n\n"
         "commands:\n";
    for (const Command& c : commands()) {
        s << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << '\n';
    }
    s << "\nRun 'motionlab-cli COMMAND --help' for a command's options.\n"
         "Numbers are written in the shortest form that reads back to the same double.\n"
         "Exit status: 0 success, 1 output could not be written, 2 bad arguments or invalid "
         "preset.\n";
}

void printCommandHelp(const Command& c, std::ostream& s) {
    s << "usage: motionlab-cli " << c.name << " PRESET";
    for (const Option& o : c.options)
        s << " [--" << o.name << ' ' << o.valueName << ']';
    s << "\n\n" << c.summary << ".\n";
    if (!c.options.empty()) {
        s << "\noptions:\n";
        for (const Option& o : c.options) {
            const std::string flag = "--" + std::string(o.name) + " " + std::string(o.valueName);
            s << "  " << flag << std::string(flag.size() < 20 ? 20 - flag.size() : 1, ' ') << o.help
              << '\n';
        }
    }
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
