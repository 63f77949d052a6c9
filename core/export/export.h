// Export: a preset's motion or bug world baked into a glTF 2.0 animation (.gltf with its buffer
// embedded as base64, or one .glb) or a CSV trace (docs/export.md). Built in memory, then
// written atomically. No GL.
// [SECTION] Settings
// [SECTION] Exporting
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "text/field_error.h"

namespace motionlab {

// [SECTION] Settings

// The editor's default playback duration (ui::Playback::duration) and eval's: the seconds a
// motion without key times takes from u = 0 to u = 1.
inline constexpr double kDefaultPlaybackDuration = 4.0;
inline constexpr double kMinExportFps = 1.0;
inline constexpr double kMaxExportFps = 1000.0;
// The duration's range, seconds: long enough that its samples stay apart as floats.
inline constexpr double kMinExportDuration = 0.001;
inline constexpr double kMaxExportDuration = 1e6;
inline constexpr long long kMaxExportSteps = 1'000'000'000;
inline constexpr double kMinStepsPerSecond = 1.0;
inline constexpr double kMaxStepsPerSecond = 1000.0;
// The bug world's default: ten seconds at the playground's 60 steps per second.
inline constexpr long long kDefaultExportSteps = 600;
inline constexpr double kBugStepsPerSecond = 60.0;  // ui::PlaygroundSettings::stepsPerSecond

enum class ExportFormat { Gltf, Glb, Csv };
// The format a file's extension names (.gltf, .glb, .csv; case-insensitive), or nothing.
std::optional<ExportFormat> exportFormatFromPath(const std::filesystem::path& file);

// What of the preset is exported.
enum class ExportContent { Motion, Bugs };
// What a preset exports unless told otherwise: its motion when it has one, else its bug world.
ExportContent defaultExportContent(const Preset& preset);

struct ExportSettings {
    ExportContent content = ExportContent::Motion;
    // Baked samples per second (motion), key states per second (bugs: a state every
    // round(stepsPerSecond / fps) steps, at least every step).
    double fps = 60.0;
    // Motion: the seconds from u = 0 to u = 1 when the key poses have no times (none:
    // kDefaultPlaybackDuration); with key times the timing map's end time is used and a given
    // duration is a warning. Bugs: the simulated seconds (steps = round(duration x
    // stepsPerSecond)); excludes steps.
    std::optional<double> duration;
    std::optional<long long> steps;  // Bugs: steps simulated (none: kDefaultExportSteps)
    double stepsPerSecond = kBugStepsPerSecond;  // Bugs: step s is at time s / stepsPerSecond
    bool keyPoses = true;                        // motion glTF: the key poses as axis-triad nodes
    bool obstacles = true;                       // motion glTF: the obstacles as static mesh nodes
};

// The first problem of the settings ("fps", "duration", "steps", "steps_per_second"), or nothing.
std::optional<FieldError> validate(const ExportSettings& settings);

// [SECTION] Exporting

// The fraction done, 0 to 1; returning false cancels. May be empty.
using ExportProgress = std::function<bool(double fraction)>;

struct ExportResult {
    std::string bytes;  // the file's content: glTF JSON, GLB or CSV (empty on failure)
    std::string error;  // empty on success; names the file and the field where there is one
    std::vector<std::string> warnings;
    bool cancelled = false;
    long long frames = 0;   // motion: baked samples; bugs: states recorded
    std::size_t nodes = 0;  // glTF nodes (0 for CSV)
    bool ok() const { return error.empty() && !cancelled; }
};

// Builds the export of the preset's motion or bug world (settings.content) in memory. meshes is
// buildSceneMeshes(preset, ...) (the object and obstacles of a motion); it may be null for bugs
// and for CSV. fileLabel names the preset in errors. Never throws (bad_alloc aside).
ExportResult buildExport(const Preset& preset, const SceneMeshes* meshes, ExportFormat format,
                         const ExportSettings& settings, const std::string& fileLabel,
                         const ExportProgress& progress = {});

// buildExport in the format of file's extension, then the bytes written with
// replaceFileAtomically (a failed or cancelled export leaves any previous file as it was).
ExportResult exportToFile(const Preset& preset, const SceneMeshes* meshes,
                          const std::filesystem::path& file, const ExportSettings& settings,
                          const std::string& fileLabel, const ExportProgress& progress = {});

}  // namespace motionlab
