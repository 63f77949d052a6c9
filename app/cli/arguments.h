// A command's row in the tool's table (name, summary, options, handler, details), the parsing
// of its arguments, the readers of option values, the loading of the PRESET argument, and the
// per-command help.
// [SECTION] Commands and their arguments
// [SECTION] Parsing
// [SECTION] Option values
// [SECTION] The PRESET argument
// [SECTION] Help
#pragma once

#include <exception>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "preset/preset.h"
#include "preset/scene_meshes.h"

namespace motionlab::cli {

// [SECTION] Commands and their arguments

// One call's arguments, as parseArguments split them.
struct Arguments {
    std::string preset;  // the PRESET argument ("-" for standard input); empty only with help
    // The options given, by name without the leading "--": a flag maps to "", an option with
    // a value to its text (the last one given wins).
    std::map<std::string, std::string, std::less<>> options;
    bool help = false;  // --help or -h was given
};

struct Option {
    std::string_view name;       // without the leading "--"
    std::string_view valueName;  // empty for a flag, which takes no value
    std::string_view help;
};

// A row of the command table (commands.h). The string views point to text of static storage.
struct Command {
    std::string_view name;     // what the user types: "eval"
    std::string_view summary;  // one line, lower case, no final period: the tool help's line
    std::vector<Option> options;
    // Runs the command: the exit status (cli.h). Throws UsageError for a bad argument, before
    // anything is written to out.
    int (*handler)(const Arguments&, std::ostream& out, std::ostream& err);
    std::string_view details = {};  // printed by --help after the options: the output format
};

// A bad call: run() prints "motionlab-cli COMMAND: " and the message, then the command's help,
// on err, and exits with kExitUsage.
class UsageError : public std::exception {
  public:
    explicit UsageError(std::string message) : message_(std::move(message)) {}
    const char* what() const noexcept override { return message_.c_str(); }

  private:
    std::string message_;
};

// [SECTION] Parsing

// Splits "PRESET --name value --flag --name=value" according to the command's options; --help
// and -h anywhere set help. A usage error for an unknown option, a flag with a value, an option
// without one, a second PRESET, or no PRESET without --help.
Arguments parseArguments(const Command& command, std::span<const std::string> args);

// [SECTION] Option values

// A whole number in [lo, hi] (fallback when the option is not given), or a usage error naming
// the option.
long long integerOption(const Arguments& args, std::string_view name, long long fallback,
                        long long lo, long long hi);

// One of choices (fallback when the option is not given), or a usage error listing them.
std::string choiceOption(const Arguments& args, std::string_view name, std::string fallback,
                         std::initializer_list<std::string_view> choices);

// A finite number in [lo, hi], in decimal or exponent form without a leading '+' ("1.5",
// "-0.25", "2e-1"); nothing when the option is not given; a usage error naming the option.
std::optional<double> numberOption(const Arguments& args, std::string_view name, double lo,
                                   double hi);

// Whether the option (or flag) was given.
bool hasOption(const Arguments& args, std::string_view name);

// [SECTION] The PRESET argument

// The PRESET argument that names standard input.
inline constexpr std::string_view kStandardInputArgument = "-";

// args.preset as messages name it: "<stdin>" for "-", else the path as given.
std::string presetLabel(const Arguments& args);

// The folder that OBJ files named by the preset are resolved against: the preset's own folder,
// or the working folder for standard input.
std::filesystem::path presetFolder(const Arguments& args);

// Loads args.preset (standard input for "-", read to its end), printing its warnings on err; on
// failure prints the error and returns nothing. Messages name the file by presetLabel.
std::optional<Preset> load(const Arguments& args, std::ostream& err);

// Builds the meshes of the preset's object and obstacles (buildSceneMeshes, OBJ files resolved
// against presetFolder), printing their warnings on err; on failure prints the error (the
// preset, the field, the OBJ file and line) and returns nothing.
std::optional<SceneMeshes> loadMeshes(const Arguments& args, const Preset& preset,
                                      std::ostream& err);

// [SECTION] Help

// The command's --help: usage line, summary, options, details.
void printCommandHelp(const Command& command, std::ostream& s);

}  // namespace motionlab::cli
