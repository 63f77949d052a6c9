// Triangle meshes: positions, triangles and the unique edges derived once from them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "math/pose.h"
#include "math/types.h"

namespace motionlab {

// An indexed triangle mesh in its own (object) coordinates. Triangles are counter-clockwise seen
// from outside when the mesh is closed; open meshes (an OBJ of a single sheet) are allowed.
struct TriMesh {
    std::vector<Vec3> positions;
    std::vector<std::array<std::int32_t, 3>> triangles;  // indices into positions
    // Every edge of a triangle once, as (a, b) with a < b, sorted. Filled by deriveEdges().
    std::vector<std::array<std::int32_t, 2>> edges;

    // Recomputes edges from triangles. O(T log T).
    void deriveEdges();
    bool empty() const { return triangles.empty(); }
};

// The axis-aligned bounding box of a set of points (lo > hi when empty).
struct Box3 {
    Vec3 lo{1e300, 1e300, 1e300};
    Vec3 hi{-1e300, -1e300, -1e300};
    void add(const Vec3& p);
    void add(const Box3& b);
    bool empty() const { return lo.x > hi.x; }
    bool overlaps(const Box3& b) const;
};
Box3 bounds(const TriMesh& mesh);

// The mesh with every position mapped by pose (world coordinates); triangles and edges copied.
TriMesh transformed(const TriMesh& mesh, const Pose& pose);

}  // namespace motionlab
