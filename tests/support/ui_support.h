// Shared helpers for the ui tests that need no editor: a fresh scratch folder.
#pragma once

#include <unistd.h>  // getpid

#include <filesystem>
#include <string>

namespace motionlab::test {

// A fresh empty folder under the temporary folder, named after this process and name; the test
// removes it.
inline std::filesystem::path scratch(const std::string& name) {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() /
        ("motionlab-doc-test-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

}  // namespace motionlab::test
