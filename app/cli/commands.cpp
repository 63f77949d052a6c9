// The command table (commands.h).
#include "commands.h"

namespace motionlab::cli {

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        evalCommand(),      // eval.cpp
        screwsCommand(),    // screws.cpp
        refineCommand(),    // refine.cpp
        analyzeCommand(),   // analyze.cpp
        validateCommand(),  // validate.cpp
        simulateCommand(),  // simulate.cpp
        contactCommand(),   // contact.cpp
        warpCommand(),      // warp.cpp
        sweepCommand(),     // sweep.cpp
        exportCommand(),    // export.cpp
    };
    return table;
}

}  // namespace motionlab::cli
