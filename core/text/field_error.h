// What is wrong with one field of an editable spec (a MotionSpec, a BugWorldSpec): what every
// validate() returns, and what the preset reader turns into a diagnostic that names the file.
#pragma once

#include <string>

namespace motionlab {

struct FieldError {
    // The field's JSON path inside its preset section: "keyposes[2].rotation" in "motion",
    // "physics.repulsion_radius" or "bugs[2].mass" in "bugs", "dt". Empty for the whole section.
    std::string field;
    std::string message;  // what was expected, and what was found
    // "field: message" (or the message alone when field is empty).
    std::string toString() const { return field.empty() ? message : field + ": " + message; }
};

}  // namespace motionlab
