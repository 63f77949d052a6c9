// The tool's commands: the table that run() dispatches on and the tool help lists. Each row is
// built by a function of its own file (eval.cpp, ...): a new command is that file, its
// declaration here and its row in commands().
#pragma once

#include <vector>

#include "arguments.h"

namespace motionlab::cli {

// Every command, in the order the tool help lists them. Built once.
const std::vector<Command>& commands();

// The rows of the table, each defined in the file of its name.
Command evalCommand();
Command screwsCommand();
Command refineCommand();
Command analyzeCommand();
Command validateCommand();
Command simulateCommand();
Command contactCommand();
Command warpCommand();
Command sweepCommand();
Command exportCommand();

}  // namespace motionlab::cli
