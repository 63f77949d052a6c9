// The export's entry points: the format of a file name, the settings' rules, the checks of the
// preset against the content asked for, and the dispatch to the writers (writers.h).
#include "export/export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <system_error>

#include "export/bake.h"
#include "export/writers.h"
#include "motion/limits.h"
#include "motion/motion.h"
#include "preset/atomic_file.h"
#include "text/format.h"

namespace motionlab {

namespace {

using text::formatNumber;

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::optional<FieldError> rangeError(const char* field, double value, double lo, double hi,
                                     const char* what) {
    if (value >= lo && value <= hi) return std::nullopt;
    return FieldError{field, std::string("must be ") + what + " from " + formatNumber(lo) + " to " +
                                 formatNumber(hi) + ", got " + formatNumber(value)};
}

ExportResult failure(std::string error, std::vector<std::string> warnings = {}) {
    ExportResult result;
    result.error = std::move(error);
    result.warnings = std::move(warnings);
    return result;
}

// Animated values per bug and key: glTF's floats, CSV's numbers.
long long valuesPerBugKey(ExportFormat format, int legs) {
    return format == ExportFormat::Csv ? 10 + 4LL * legs : 7 + 3LL * legs;
}

ExportResult buildMotion(const Preset& preset, const SceneMeshes* meshes, ExportFormat format,
                         const ExportSettings& settings, const std::string& fileLabel,
                         const ExportProgress& progress) {
    if (!preset.hasMotion()) return failure(fileLabel + ": has no motion section");
    if (format != ExportFormat::Csv && meshes == nullptr)
        return failure(fileLabel + ": a glTF export of a motion needs the preset's meshes");
    if (const std::optional<FieldError> error = checkRefinedPoseLimit(preset.motion, "the levels"))
        return failure(fileLabel + ": motion." + error->toString());
    ExportResult result;
    if (settings.steps) result.warnings.push_back("steps is ignored: it is for bug worlds");
    MotionSamples samples;
    if (const std::optional<FieldError> error =
            planMotionSamples(preset.motion, settings, samples, result.warnings))
        return failure(error->toString(), std::move(result.warnings));
    Motion motion;
    motion.update(preset.motion);
    if (format == ExportFormat::Csv) {
        writeMotionCsv(motion, samples, progress, result);
    } else {
        writeMotionGltf(motion, samples, *meshes, settings, format == ExportFormat::Glb, progress,
                        result);
    }
    return result;
}

ExportResult buildBugs(const Preset& preset, ExportFormat format, const ExportSettings& settings,
                       const std::string& fileLabel, const ExportProgress& progress) {
    if (!preset.bugs) return failure(fileLabel + ": has no bugs section");
    const BugWorldSpec& spec = *preset.bugs;
    if (const std::optional<FieldError> error = validate(spec))
        return failure(fileLabel + ": bugs." + error->toString());
    const BugKeys keys = planBugKeys(settings);
    // Checked before anything is simulated: the values the export would hold.
    const double values = static_cast<double>(keys.count) * static_cast<double>(spec.bugs.size()) *
                          static_cast<double>(valuesPerBugKey(format, spec.gait.legs));
    if (values > static_cast<double>(kMaxExportValues))
        return failure(std::string(settings.duration ? "duration" : "steps") + ": " +
                       std::to_string(keys.count) + " states of " +
                       std::to_string(spec.bugs.size()) + " bugs are " + formatNumber(values) +
                       " values, over the limit of " + std::to_string(kMaxExportValues) +
                       " of one export; lower the steps or the fps");
    ExportResult result;
    if (format == ExportFormat::Csv) {
        writeBugsCsv(spec, keys, progress, result);
    } else {
        writeBugsGltf(spec, keys, format == ExportFormat::Glb, progress, result);
    }
    return result;
}

}  // namespace

std::optional<ExportFormat> exportFormatFromPath(const std::filesystem::path& file) {
    const std::string extension = lowercase(file.extension().string());
    if (extension == ".gltf") return ExportFormat::Gltf;
    if (extension == ".glb") return ExportFormat::Glb;
    if (extension == ".csv") return ExportFormat::Csv;
    return std::nullopt;
}

ExportContent defaultExportContent(const Preset& preset) {
    return preset.hasMotion() ? ExportContent::Motion : ExportContent::Bugs;
}

std::optional<FieldError> validate(const ExportSettings& settings) {
    if (auto error = rangeError("fps", settings.fps, kMinExportFps, kMaxExportFps, "a rate"))
        return error;
    if (settings.duration)
        if (auto error = rangeError("duration", *settings.duration, kMinExportDuration,
                                    kMaxExportDuration, "a number of seconds"))
            return error;
    if (settings.steps && (*settings.steps < 0 || *settings.steps > kMaxExportSteps))
        return FieldError{"steps", "must be a number of steps from 0 to " +
                                       std::to_string(kMaxExportSteps) + ", got " +
                                       std::to_string(*settings.steps)};
    if (auto error = rangeError("steps_per_second", settings.stepsPerSecond, kMinStepsPerSecond,
                                kMaxStepsPerSecond, "a rate"))
        return error;
    if (settings.content == ExportContent::Bugs && settings.duration && settings.steps)
        return FieldError{"steps", "a duration and steps exclude each other; give one"};
    return std::nullopt;
}

ExportResult buildExport(const Preset& preset, const SceneMeshes* meshes, ExportFormat format,
                         const ExportSettings& settings, const std::string& fileLabel,
                         const ExportProgress& progress) {
    if (const std::optional<FieldError> error = validate(settings))
        return failure(error->toString());
    ExportResult result = settings.content == ExportContent::Motion
                              ? buildMotion(preset, meshes, format, settings, fileLabel, progress)
                              : buildBugs(preset, format, settings, fileLabel, progress);
    if (!result.ok()) result.bytes.clear();
    return result;
}

ExportResult exportToFile(const Preset& preset, const SceneMeshes* meshes,
                          const std::filesystem::path& file, const ExportSettings& settings,
                          const std::string& fileLabel, const ExportProgress& progress) {
    const std::string name = file.string();
    const std::optional<ExportFormat> format = exportFormatFromPath(file);
    if (!format)
        return failure(name + ": the file name must end in .gltf, .glb or .csv (the format)");
    // Checked first, so that a long export does not end in an error it could have given at once.
    const std::filesystem::path folder = file.parent_path();
    std::error_code ec;
    if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
        return failure(name + ": the folder " + folder.string() + " does not exist");
    ExportResult result = buildExport(preset, meshes, *format, settings, fileLabel, progress);
    if (!result.ok()) return result;
    if (const std::optional<std::string> error = replaceFileAtomically(file, result.bytes)) {
        result.error = name + ": " + *error;
        result.bytes.clear();
    }
    return result;
}

}  // namespace motionlab
