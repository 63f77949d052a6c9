// The shapes a preset names for the moving object and the obstacles (docs/presets.md, "Objects
// and obstacles"), and the meshes built from them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

enum class ShapeKind {
    Dart,    // the editor's dart: nose +Z, fin +Y, 1.6 long at scale 1
    Box,     // centred on the origin, edges along I, J, K; size = full lengths
    Sphere,  // an icosphere of the given radius centred on the origin
    Mesh,    // an OBJ file, resolved relative to the preset's folder, scaled by scale
};

// Ranges (a spec outside them fails validate()).
inline constexpr double kMinShapeLength = 1e-6;  // box sides, radius, scale
inline constexpr double kMaxShapeLength = 1e6;
inline constexpr int kMaxSphereSubdivision = 7;      // 20 * 4^7 = 327,680 triangles
inline constexpr int kDefaultSphereSubdivision = 3;  // 1,280 triangles: round on screen
inline constexpr int kMaxObstacles = 10000;

// One shape as the preset stores it: {"shape":"box","size":[sx,sy,sz]},
// {"shape":"sphere","radius":r[,"subdivision":n]}, {"shape":"dart"[,"scale":s]},
// {"mesh":"name.obj"[,"scale":s]}. Optional fields are kept as read so that load -> save -> load
// is exact.
struct ShapeSpec {
    ShapeKind kind = ShapeKind::Dart;
    Vec3 size{1.0, 1.0, 1.0};        // Box
    double radius = 0.5;             // Sphere
    std::optional<int> subdivision;  // Sphere; none: kDefaultSphereSubdivision
    std::string mesh;                // Mesh: the file name as written in the preset
    std::optional<double> scale;     // Dart and Mesh; none: 1

    bool operator==(const ShapeSpec&) const = default;
};

// A static obstacle: a shape placed like a key pose.
struct ObstacleSpec {
    ShapeSpec shape;
    Vec3 position{0.0, 0.0, 0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z); unit

    bool operator==(const ObstacleSpec&) const = default;
    Pose pose() const { return Pose::fromPositionRotation(position, rotation); }
};

// The "scene" section of a preset.
struct SceneSpec {
    std::vector<ObstacleSpec> obstacles;
    bool operator==(const SceneSpec&) const = default;
};

// The first problem of a shape (field relative to the shape: "size", "radius", "mesh"), or none.
std::optional<FieldError> validate(const ShapeSpec& shape);
// The first problem of a scene ("obstacles[3].rotation", "obstacles[0].size"), or none.
std::optional<FieldError> validate(const SceneSpec& scene);

// [SECTION] Built-in meshes (closed, outward counter-clockwise triangles, edges derived).
TriMesh makeDart(double scale = 1.0);
TriMesh makeBox(const Vec3& size);
TriMesh makeIcosphere(double radius, int subdivision = kDefaultSphereSubdivision);

// The result of building a shape: the mesh, or an error that names the file (for a mesh: the OBJ
// file's path and, where known, its line) and what is wrong.
struct MeshBuildResult {
    std::optional<TriMesh> mesh;
    std::string error;
    bool ok() const { return mesh.has_value(); }
};

// Builds the shape's mesh in its object coordinates. A Mesh shape's file is resolved relative to
// baseFolder (the preset's folder) unless it is absolute; it is read with tinyobjloader,
// triangulated, and scaled. A missing, unreadable or malformed OBJ, or one with no triangles, is
// an error. Never throws.
MeshBuildResult buildMesh(const ShapeSpec& shape, const std::filesystem::path& baseFolder);

}  // namespace motionlab
