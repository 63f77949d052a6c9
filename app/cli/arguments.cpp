// How a command reads its arguments and prints its help (arguments.h).
// [SECTION] Parsing
// [SECTION] Option values
// [SECTION] The PRESET argument
// [SECTION] Help
#include "arguments.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <system_error>
#include <utility>

#include "text/format.h"

namespace motionlab::cli {

// [SECTION] Parsing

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
            const Option* option = nullptr;
            for (const Option& candidate : command.options)
                if (candidate.name == name) option = &candidate;
            if (option == nullptr) {
                throw UsageError("unknown option --" + name + " for '" + std::string(command.name) +
                                 "'");
            }
            if (option->valueName.empty()) {
                if (value) throw UsageError("option --" + name + " takes no value");
                parsed.options[name] = "";
                continue;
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

// [SECTION] Option values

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

std::optional<double> numberOption(const Arguments& args, std::string_view name, double lo,
                                   double hi) {
    const auto it = args.options.find(name);
    if (it == args.options.end()) return std::nullopt;
    const std::string& text = it->second;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value) ||
        value < lo || value > hi) {
        std::string range;
        text::appendNumber(range, lo);
        range += " to ";
        text::appendNumber(range, hi);
        throw UsageError("--" + std::string(name) + " must be a number from " + range + ", got '" +
                         text + "'");
    }
    return value;
}

bool hasOption(const Arguments& args, std::string_view name) {
    return args.options.find(name) != args.options.end();
}

// [SECTION] The PRESET argument

std::string presetLabel(const Arguments& args) {
    return args.preset == kStandardInputArgument ? "<stdin>" : args.preset;
}

std::filesystem::path presetFolder(const Arguments& args) {
    if (args.preset == kStandardInputArgument) return std::filesystem::current_path();
    return std::filesystem::path(args.preset).parent_path();
}

std::optional<SceneMeshes> loadMeshes(const Arguments& args, const Preset& preset,
                                      std::ostream& err) {
    SceneMeshesResult scene = buildSceneMeshes(preset, presetFolder(args), presetLabel(args));
    for (const PresetDiagnostic& w : scene.warnings)
        err << "warning: " << w.toString() << '\n';
    if (!scene.ok()) {
        err << "error: " << scene.error->toString() << '\n';
        return std::nullopt;
    }
    return std::move(scene.meshes);
}

std::optional<Preset> load(const Arguments& args, std::ostream& err) {
    PresetLoadResult result = args.preset == kStandardInputArgument
                                  ? loadPreset(stdin, presetLabel(args))
                                  : loadPreset(args.preset);
    for (const PresetDiagnostic& w : result.warnings)
        err << "warning: " << w.toString() << '\n';
    if (!result.ok()) {
        err << "error: " << result.error->toString() << '\n';
        return std::nullopt;
    }
    return std::move(*result.preset);
}

// [SECTION] Help

namespace {

// "--name VALUE", or "--name" for a flag.
std::string optionSynopsis(const Option& o) {
    std::string text = "--" + std::string(o.name);
    if (!o.valueName.empty()) text += " " + std::string(o.valueName);
    return text;
}

}  // namespace

void printCommandHelp(const Command& command, std::ostream& s) {
    s << "usage: motionlab-cli " << command.name << " PRESET";
    for (const Option& o : command.options)
        s << " [" << optionSynopsis(o) << ']';
    s << "\n\n" << command.summary << ".\n";
    if (!command.options.empty()) {
        s << "\noptions:\n";
        for (const Option& o : command.options) {
            const std::string flag = optionSynopsis(o);
            s << "  " << flag << std::string(flag.size() < 20 ? 20 - flag.size() : 1, ' ') << o.help
              << '\n';
        }
    }
    if (!command.details.empty()) s << '\n' << command.details;
}

}  // namespace motionlab::cli
