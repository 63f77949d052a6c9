// What the commands that bake a motion share: the subdivision options --scheme, --levels and
// --s, which replace the preset's motion.scheme, motion.levels and motion.s for one run, and
// the loading of the preset and its motion.
// [SECTION] Subdivision options
// [SECTION] Loading
#pragma once

#include <iosfwd>
#include <optional>
#include <vector>

#include "arguments.h"
#include "motion/limits.h"
#include "motion/spec.h"
#include "preset/preset.h"

namespace motionlab::cli {

// [SECTION] Subdivision options

// options, then --scheme, --levels and --s: the options of a command that bakes the motion.
std::vector<Option> withSubdivisionOptions(std::vector<Option> options);

// The values of --scheme, --levels and --s that were given.
struct SubdivisionOverrides {
    std::optional<Scheme> scheme;
    std::optional<int> levels;
    std::optional<double> s;
    bool any() const { return scheme || levels || s; }
};

// The overrides given on the command line, checked like the preset checks them (a usage error
// for a bad value), before the preset is read.
SubdivisionOverrides readOverrides(const Arguments& args);

// Applies the overrides to the motion. --s with a scheme that does not use it is a warning on
// err, as motion.s is in a preset.
void applyOverrides(const SubdivisionOverrides& overrides, MotionSpec& motion, std::ostream& err);

// [SECTION] Loading

// Loads the preset and applies the overrides: the motion to bake, or nothing (the error printed,
// also for a preset without a motion).
std::optional<MotionSpec> loadMotion(const Arguments& args, const SubdivisionOverrides& overrides,
                                     std::ostream& err);

// Whether baking spec stays within kMaxRefinedPoses (motion/limits.h), checked before anything
// is built; otherwise prints the error (the file, "motion.levels", the figures and --levels,
// which lowers them) and returns false: the command exits with kExitUsage.
bool withinLimits(const Arguments& args, const MotionSpec& spec, std::ostream& err);

}  // namespace motionlab::cli
