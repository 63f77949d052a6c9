#include "geometry/shape.h"

namespace motionlab {

// STUB: implemented by the mesh part (issue 12).
std::optional<FieldError> validate(const ShapeSpec&) {
    return {};
}
std::optional<FieldError> validate(const SceneSpec&) {
    return {};
}
TriMesh makeDart(double) {
    return {};
}
TriMesh makeBox(const Vec3&) {
    return {};
}
TriMesh makeIcosphere(double, int) {
    return {};
}
MeshBuildResult buildMesh(const ShapeSpec&, const std::filesystem::path&) {
    return {};
}

}  // namespace motionlab
