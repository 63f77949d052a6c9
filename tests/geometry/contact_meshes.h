// Meshes for the contact tests, built here so that the tests do not depend on the shapes'
// code: an axis-aligned box and an icosphere, closed, outward counter-clockwise, edges derived.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "math/types.h"

namespace motionlab::test {

inline void deriveTestEdges(TriMesh& mesh) {
    mesh.edges.clear();
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            const std::int32_t a = t[static_cast<std::size_t>(i)];
            const std::int32_t b = t[static_cast<std::size_t>((i + 1) % 3)];
            mesh.edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(mesh.edges.begin(), mesh.edges.end());
    mesh.edges.erase(std::unique(mesh.edges.begin(), mesh.edges.end()), mesh.edges.end());
}

// Centred on the origin, full side lengths size.
inline TriMesh testBox(const Vec3& size) {
    TriMesh m;
    const Vec3 h = 0.5 * size;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(
            Vec3((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z));
    // Each face as two triangles, counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    deriveTestEdges(m);
    return m;
}

// An icosahedron subdivided level times, its vertices pushed onto the sphere.
inline TriMesh testIcosphere(double radius, int level) {
    TriMesh m;
    const double p = (1.0 + std::sqrt(5.0)) / 2.0;
    const double v[12][3] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                             {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                             {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    for (const auto& x : v)
        m.positions.push_back(radius * glm::normalize(Vec3(x[0], x[1], x[2])));
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> middles;
        const auto middle = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            const auto it = middles.find(key);
            if (it != middles.end()) return it->second;
            const Vec3 x =
                m.positions[static_cast<std::size_t>(a)] + m.positions[static_cast<std::size_t>(b)];
            m.positions.push_back(radius * glm::normalize(x));
            const int index = static_cast<int>(m.positions.size()) - 1;
            middles.emplace(key, index);
            return index;
        };
        std::vector<std::array<std::int32_t, 3>> next;
        for (const auto& t : m.triangles) {
            const int a = middle(t[0], t[1]), b = middle(t[1], t[2]), c = middle(t[2], t[0]);
            next.push_back({t[0], a, c});
            next.push_back({t[1], b, a});
            next.push_back({t[2], c, b});
            next.push_back({a, b, c});
        }
        m.triangles = next;
    }
    deriveTestEdges(m);
    return m;
}

}  // namespace motionlab::test
