// The checks that validate(spec) and validate(world) share, each the first problem found in one
// part of a bug world, with its field's path. Private to core/bugs.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bugs/spec.h"

namespace motionlab::bug_checks {

std::optional<FieldError> checkRing(const Ring& ring);
std::optional<FieldError> checkTrees(const std::vector<Tree>& trees);
std::optional<FieldError> checkBugCount(std::size_t count);
// A mass within its range and heavy enough for a stable head spring with params.
std::optional<FieldError> checkMass(const std::string& field, double mass, const BugParams& params);
// A behaviour that is one of the enum's values.
std::optional<FieldError> checkBehavior(const std::string& field, Behavior behavior);
// A steering mode that is one of the enum's values.
std::optional<FieldError> checkSteering(const std::string& field, SteeringMode mode);

}  // namespace motionlab::bug_checks
