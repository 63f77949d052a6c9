#include "geometry/mesh.h"

#include <algorithm>
#include <utility>

namespace motionlab {

void TriMesh::deriveEdges() {
    edges.clear();
    edges.reserve(triangles.size() * 3);
    for (const std::array<std::int32_t, 3>& t : triangles) {
        for (int k = 0; k < 3; ++k) {
            std::int32_t a = t[k], b = t[(k + 1) % 3];
            if (a == b) continue;  // a repeated index is no edge
            if (a > b) std::swap(a, b);
            edges.push_back({a, b});
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

void Box3::add(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

void Box3::add(const Box3& b) {
    if (b.empty()) return;
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
}

// Closed boxes: touching faces overlap. An empty box overlaps nothing.
bool Box3::overlaps(const Box3& b) const {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
           b.lo.z <= hi.z;
}

Box3 bounds(const TriMesh& mesh) {
    Box3 box;
    for (const Vec3& p : mesh.positions)
        box.add(p);
    return box;
}

TriMesh transformed(const TriMesh& mesh, const Pose& pose) {
    TriMesh out;
    out.positions.reserve(mesh.positions.size());
    for (const Vec3& p : mesh.positions)
        out.positions.push_back(pose.transformPoint(p));
    out.triangles = mesh.triangles;
    out.edges = mesh.edges;
    return out;
}

}  // namespace motionlab
