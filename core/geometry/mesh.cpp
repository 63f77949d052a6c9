#include "geometry/mesh.h"

namespace motionlab {

// STUB: implemented by the mesh part (issue 12).
void TriMesh::deriveEdges() {}
void Box3::add(const Vec3&) {}
void Box3::add(const Box3&) {}
bool Box3::overlaps(const Box3&) const {
    return false;
}
Box3 bounds(const TriMesh&) {
    return {};
}
TriMesh transformed(const TriMesh& mesh, const Pose&) {
    return mesh;
}

}  // namespace motionlab
