// Helpers for the geometry tests: properties of triangle meshes computed independently of
// core/geometry (signed volume by the divergence theorem, edge counts from the triangles).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <utility>

#include "geometry/mesh.h"

namespace motionlab::test {

// The signed volume enclosed: the sum over triangles of a . (b x c) / 6. Positive for a closed
// mesh whose triangles are counter-clockwise seen from outside.
inline double signedVolume(const TriMesh& mesh) {
    double volume = 0.0;
    for (const auto& t : mesh.triangles) {
        const Vec3& a = mesh.positions[t[0]];
        const Vec3& b = mesh.positions[t[1]];
        const Vec3& c = mesh.positions[t[2]];
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume / 6.0;
}

// How many triangles hold each directed edge (a, b), a -> b in the triangle's order.
inline std::map<std::pair<int, int>, int> directedEdges(const TriMesh& mesh) {
    std::map<std::pair<int, int>, int> count;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            ++count[{t[k], t[(k + 1) % 3]}];
    return count;
}

// Closed and consistently oriented: every directed edge is in exactly one triangle and its
// reverse in exactly one other, so every undirected edge is in exactly two.
inline bool closedAndOriented(const TriMesh& mesh) {
    const auto count = directedEdges(mesh);
    for (const auto& [edge, n] : count) {
        if (n != 1) return false;
        const auto reverse = count.find({edge.second, edge.first});
        if (reverse == count.end() || reverse->second != 1) return false;
    }
    return true;
}

// V - E + F with E counted from the triangles (not from mesh.edges).
inline long eulerCharacteristic(const TriMesh& mesh) {
    std::map<std::pair<int, int>, int> undirected;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            ++undirected[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    return static_cast<long>(mesh.positions.size()) - static_cast<long>(undirected.size()) +
           static_cast<long>(mesh.triangles.size());
}

inline double triangleArea(const TriMesh& mesh, std::size_t i) {
    const auto& t = mesh.triangles[i];
    return 0.5 * glm::length(glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                        mesh.positions[t[2]] - mesh.positions[t[0]]));
}

inline double surfaceArea(const TriMesh& mesh) {
    double area = 0.0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        area += triangleArea(mesh, i);
    return area;
}

}  // namespace motionlab::test
