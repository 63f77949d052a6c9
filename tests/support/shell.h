// For end-to-end tests that run the project's programs through the shell.
#pragma once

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

}  // namespace motionlab::test
