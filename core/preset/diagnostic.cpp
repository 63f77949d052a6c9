#include "preset/diagnostic.h"

namespace motionlab {

std::string PresetDiagnostic::toString() const {
    if (path.empty()) return file + ": " + message;
    return file + ": " + path + ": " + message;
}

}  // namespace motionlab
