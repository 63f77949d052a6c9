// The subdivision options and the loading of a preset's motion (motion_options.h).
// [SECTION] Subdivision options
// [SECTION] Loading
#include "motion_options.h"

#include <ostream>
#include <string>
#include <utility>

namespace motionlab::cli {

// [SECTION] Subdivision options

namespace {

const std::vector<Option>& subdivisionOptions() {
    static const std::vector<Option> options = {
        {"scheme", "NAME",
         "override motion.scheme: polyscrew, fourpoint, jarek, bspline or jspline"},
        {"levels", "N", "override motion.levels: subdivision levels, 0 to 8"},
        {"s", "X", "override motion.s: the J-spline parameter for jspline, -1.5 to 4"},
    };
    return options;
}

}  // namespace

std::vector<Option> withSubdivisionOptions(std::vector<Option> options) {
    const std::vector<Option>& subdivision = subdivisionOptions();
    options.insert(options.end(), subdivision.begin(), subdivision.end());
    return options;
}

SubdivisionOverrides readOverrides(const Arguments& args) {
    SubdivisionOverrides overrides;
    if (const auto it = args.options.find("scheme"); it != args.options.end()) {
        overrides.scheme = schemeFromName(it->second);
        if (!overrides.scheme) {
            std::string names;
            for (const Scheme scheme : kSchemes)
                names += (names.empty() ? "" : ", ") + std::string(schemeName(scheme));
            throw UsageError("--scheme must be one of " + names + ", got '" + it->second + "'");
        }
    }
    if (hasOption(args, "levels"))
        overrides.levels = static_cast<int>(integerOption(args, "levels", 0, 0, kMaxLevels));
    overrides.s = numberOption(args, "s", kMinJSplineS, kMaxJSplineS);
    return overrides;
}

void applyOverrides(const SubdivisionOverrides& overrides, MotionSpec& motion, std::ostream& err) {
    SubdivisionSettings& settings = motion.subdivision;
    if (overrides.scheme) settings.scheme = *overrides.scheme;
    if (overrides.levels) settings.levels = *overrides.levels;
    if (overrides.s) {
        settings.s = *overrides.s;
        if (settings.scheme != Scheme::JSpline) {
            err << "warning: --s is used only by the scheme jspline; "
                << schemeName(settings.scheme) << " ignores it\n";
        }
    }
}

// [SECTION] Loading

std::optional<MotionSpec> loadMotion(const Arguments& args, const SubdivisionOverrides& overrides,
                                     std::ostream& err) {
    std::optional<Preset> preset = load(args, err);
    if (!preset) return std::nullopt;
    if (!preset->hasMotion()) {
        err << "error: " << presetLabel(args)
            << ": has no motion section (it holds a bug world: try 'motionlab-cli simulate')\n";
        return std::nullopt;
    }
    applyOverrides(overrides, preset->motion, err);
    return std::move(preset->motion);
}

bool withinLimits(const Arguments& args, const MotionSpec& spec, std::ostream& err) {
    const std::optional<FieldError> error = checkRefinedPoseLimit(spec, "--levels");
    if (!error) return true;
    err << "error: " << presetLabel(args) << ": motion." << error->toString() << '\n';
    return false;
}

}  // namespace motionlab::cli
