// Presets: the JSON file format (see docs/presets.md), loading with precise errors, atomic save.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bugs/spec.h"
#include "geometry/shape.h"
#include "geometry/twister.h"
#include "motion/spec.h"
#include "preset/diagnostic.h"
#include "preset/view.h"

namespace motionlab {

// The preset format version this build reads and writes.
inline constexpr int kPresetVersion = 1;

// The whole document a preset file holds: a motion, a bug world, a Twister warp, or several, and
// optionally how the editor shows it. Each section is parsed and written by its own section
// functions; later ones (contact) are added the same way.
struct Preset {
    std::string name;
    // The "motion" section. A preset without one has no key poses here (a motion section always
    // has at least two), which hasMotion() tells; it is then not written.
    MotionSpec motion;
    // The "bugs" section: the walking-bug world (docs/bugs.md), if the preset has one.
    std::optional<BugWorldSpec> bugs;
    // The "view" section (preset/view.h): traced points, ghosts, helices, axes and the camera,
    // if the preset has one. It describes how the rest is shown, so a preset of only a view is
    // not a document. motionlab-cli reads and ignores it; the editor writes it when it saves.
    std::optional<ViewSpec> view;
    // "motion.object": the moving object's shape. None: the dart at scale 1, as before.
    std::optional<ShapeSpec> object;
    // The "scene" section: static obstacles (docs/presets.md, "Objects and obstacles").
    std::optional<SceneSpec> scene;
    // The "twister" section: a mesh and the handles that warp it (docs/twister.md).
    std::optional<TwisterSpec> twister;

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
// Reads and parses a preset file. A missing or unreadable file, or one larger than 64 MiB, is an
// error. Never throws.
PresetLoadResult loadPreset(const std::filesystem::path& file);
// Reads stream to its end and parses it, fileLabel naming it in every diagnostic: standard input
// as loadPreset(stdin, "<stdin>"). At most 64 MiB and one byte are read: a longer stream is an
// error, as is an empty one. Never throws.
PresetLoadResult loadPreset(std::FILE* stream, const std::string& fileLabel);

// The rules of a valid preset, section by section: a motion (if it has one) passes
// validate(MotionSpec), its object validate(ShapeSpec), a bug world validate(BugWorldSpec), a
// scene validate(SceneSpec), a twister validate(TwisterSpec), a view validate(ViewSpec), and it
// has at least a motion, a bug world or a twister. OBJ files are not opened here (buildSceneMeshes,
// preset/scene_meshes.h, reads them). The first problem as a diagnostic that names fileLabel and
// the field's full path
// ("motion.keyposes[2].rotation", "bugs.physics.repulsion_radius", "scene.obstacles[1].size[0]",
// "view.ghosts"), or nothing. What
// the reader checks after reading each section, and what an editor checks before it accepts an
// edit.
std::optional<PresetDiagnostic> validate(const Preset& preset, const std::string& fileLabel);

// The preset as JSON text (2-space indent, shortest round-trip form of every double).
std::string serializePreset(const Preset& preset);
// Writes the preset to a temporary file in the folder of the file it replaces, then renames it
// over that file (replaceFileAtomically, preset/atomic_file.h), so a failed save leaves any
// previous file intact. A symbolic link at file is followed: the file it points to is replaced
// with the same permissions (and owner where the process may), and the link stays a link.
// Returns the error, or nothing on success.
std::optional<PresetDiagnostic> savePreset(const std::filesystem::path& file, const Preset& preset);

}  // namespace motionlab
