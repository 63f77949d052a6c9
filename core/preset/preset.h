// Presets: the JSON file format (see docs/presets.md), loading with precise errors, atomic save.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bugs/world.h"
#include "motion/spec.h"

namespace motionlab {

// The preset format version this build reads and writes.
inline constexpr int kPresetVersion = 1;

// An error or warning about a preset: which file, which field (a JSON path such as
// "motion.keyposes[2].rotation", empty for the whole file) and what was expected.
struct PresetDiagnostic {
    std::string file;     // the path as given, or a label such as "<stdin>"
    std::string path;     // JSON path of the field; empty when the problem is the file itself
    std::string message;  // what is wrong and what was expected
    // "file: path: message" (or "file: message" when path is empty): one line for a user.
    std::string toString() const;
};

// The whole document a preset file holds: a motion, a bug world, or both. Each section is
// parsed and written by its own section functions; later ones (contact) are added the same way.
struct Preset {
    std::string name;
    // The "motion" section. A preset without one has no key poses here (a motion section always
    // has at least two), which hasMotion() tells; it is then not written.
    MotionSpec motion;
    // The "bugs" section: the walking-bug world (docs/bugs.md), if the preset has one.
    std::optional<BugWorldSpec> bugs;

    bool hasMotion() const { return !motion.keyPoses.empty(); }
};

struct PresetLoadResult {
    std::optional<Preset> preset;            // set on success
    std::optional<PresetDiagnostic> error;   // set on failure
    std::vector<PresetDiagnostic> warnings;  // unknown fields, normalised quaternions, ...
    bool ok() const { return preset.has_value(); }
};

// Parses preset text. fileLabel names the source in every diagnostic. Never throws.
PresetLoadResult parsePreset(std::string_view text, const std::string& fileLabel);
// Reads and parses a preset file. A missing or unreadable file is an error. Never throws.
PresetLoadResult loadPreset(const std::filesystem::path& file);

// The preset as JSON text (2-space indent, shortest round-trip form of every double).
std::string serializePreset(const Preset& preset);
// Writes the preset to a temporary file in the same folder, then renames it over file, so a
// failed save leaves any previous file intact. Returns the error, or nothing on success.
std::optional<PresetDiagnostic> savePreset(const std::filesystem::path& file, const Preset& preset);

}  // namespace motionlab
