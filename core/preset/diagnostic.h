// An error or warning about a preset, as the loader, the saver and every section report it.
#pragma once

#include <string>

namespace motionlab {

// Which file, which field (a JSON path such as "motion.keyposes[2].rotation", empty for the
// whole file) and what was expected.
struct PresetDiagnostic {
    std::string file;     // the path as given, or a label such as "<stdin>"
    std::string path;     // JSON path of the field; empty when the problem is the file itself
    std::string message;  // what is wrong and what was expected
    // "file: path: message" (or "file: message" when path is empty): one line for a user.
    std::string toString() const;
};

}  // namespace motionlab
