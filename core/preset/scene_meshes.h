// The meshes a preset's object and obstacles name, built and placed: what contact (and the
// editor, and export) work on.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "preset/diagnostic.h"
#include "preset/preset.h"

namespace motionlab {

struct SceneMeshes {
    TriMesh object;                  // the moving object in its own coordinates (the dart if unset)
    std::vector<TriMesh> obstacles;  // each obstacle's mesh in its own coordinates
    std::vector<Pose> poses;         // each obstacle's placement
    // The "twister" section's mesh in its own coordinates, unwarped (empty without a twister).
    TriMesh twister;
};

struct SceneMeshesResult {
    std::optional<SceneMeshes> meshes;      // set on success
    std::optional<PresetDiagnostic> error;  // set on failure
    // Degenerate triangles dropped from an OBJ file (once per file), naming the first field
    // that uses it.
    std::vector<PresetDiagnostic> warnings;
    int objFilesRead = 0;  // OBJ files read by the call (each once, however many shapes name it)
    bool ok() const { return meshes.has_value(); }
};

// Builds every mesh of the preset (buildMesh, geometry/shape.h), OBJ files resolved relative to
// baseFolder (the preset's folder; the working folder for standard input). An error names
// fileLabel (the preset), the field ("motion.object.mesh", "scene.obstacles[2].mesh",
// "twister.mesh.mesh") and, in its message, the OBJ file and line. An OBJ file named by several
// shapes with the same scale is read once per call. A shape's own fields are checked by validate()
// (a shape that fails it is an error at its field). Never throws.
SceneMeshesResult buildSceneMeshes(const Preset& preset, const std::filesystem::path& baseFolder,
                                   const std::string& fileLabel);

}  // namespace motionlab
