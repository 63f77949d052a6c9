// For end-to-end tests that run the project's programs through the shell.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace motionlab::test {

// s in single quotes for /bin/sh, with any single quote in it escaped.
inline std::string shellQuote(const std::string& s) {
    std::string q(1, '\'');
    for (char c : s) {
        if (c == '\'') {
            q.append("'\\''");
        } else {
            q.push_back(c);
        }
    }
    q.push_back('\'');
    return q;
}

struct ShellResult {
    int exitCode = -1;  // -1 when the command could not start or did not exit normally
    std::string out;    // what it wrote to standard output (add 2>&1 to the command for both)
};

// Runs command through /bin/sh and waits for it.
inline ShellResult runShell(const std::string& command) {
    ShellResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        result.out.append(buffer, n);
    const int status = ::pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

}  // namespace motionlab::test
