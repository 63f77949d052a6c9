// motionlab-cli: run() finds the command in the table (commands.h) and runs it; the tool help.
#include "cli.h"

#include <algorithm>
#include <exception>
#include <ostream>
#include <string>

#include "arguments.h"
#include "commands.h"

namespace motionlab::cli {

namespace {

// The tool's help: usage, one line per command, the conventions every command shares.
void printToolHelp(std::ostream& s) {
    s << "usage: motionlab-cli COMMAND PRESET [OPTIONS]\n\n"
         "Key-pose motions through screws, smoothed by subdivision, their contacts with\n"
         "obstacles, the volumes they sweep, and walking bugs (see README.md, docs/presets.md,\n"
         "docs/subdivision.md, docs/contact.md, docs/sweep.md and docs/bugs.md).\n"
         "PRESET is a preset file, or - to read one from standard input.\n\n"
         "commands:\n";
    std::size_t width = 0;  // the longest name, and two spaces
    for (const Command& c : commands())
        width = std::max(width, c.name.size() + 2);
    for (const Command& c : commands())
        s << "  " << c.name << std::string(width - c.name.size(), ' ') << c.summary << '\n';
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
