// motionlab-cli: the command-line tool, as a function so tests can run it in-process.
#pragma once

#include <iosfwd>
#include <span>
#include <string>

namespace motionlab::cli {

// Exit codes of motionlab-cli.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the output could not be written
inline constexpr int kExitUsage = 2;    // bad arguments, or a preset that does not load

// Runs the tool with args (without the program name). Results go to out; errors, warnings
// and help for a bad call go to err. Nothing is written to out when the call fails. Never throws.
int run(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace motionlab::cli
