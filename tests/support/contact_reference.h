// An independent reference for contact along a motion (docs/contact.md), sharing no code with
// core/geometry's solver: meshes of boxes and icospheres built here, an exact discrete overlap
// test of two triangles (the separating-axis test), dense sampling of the pose along a
// polyscrew, then bisection between the last free and the first overlapping sample; and the
// distances that tell whether a reported contact is a real touch. Also the seeded random cases
// that the reference test and the FCL comparison (bench/) share.
// [SECTION] Meshes
// [SECTION] Triangle overlap
// [SECTION] Distances
// [SECTION] Sampling and bisection
// [SECTION] Random cases
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "math/types.h"
#include "motion/polyscrew.h"
#include "support/test_support.h"

namespace motionlab::test {

// [SECTION] Meshes

// Makes every triangle counter-clockwise seen from outside (meshes that are star-shaped about
// the origin: boxes and spheres), then derives the edges.
inline void orientOutward(TriMesh& mesh) {
    for (std::array<std::int32_t, 3>& t : mesh.triangles) {
        const Vec3& a = mesh.positions[t[0]];
        const Vec3& b = mesh.positions[t[1]];
        const Vec3& c = mesh.positions[t[2]];
        if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0) std::swap(t[1], t[2]);
    }
    mesh.deriveEdges();
}

// A box of full side lengths size centred on the origin: 8 vertices, 12 triangles.
inline TriMesh referenceBox(const Vec3& size) {
    TriMesh mesh;
    const Vec3 h = 0.5 * size;
    for (int i = 0; i < 8; ++i)
        mesh.positions.push_back(
            Vec3((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z));
    // Two triangles per face, the face given by the bit that is fixed.
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& f : faces) {
        mesh.triangles.push_back({f[0], f[1], f[2]});
        mesh.triangles.push_back({f[0], f[2], f[3]});
    }
    orientOutward(mesh);
    return mesh;
}

// An icosahedron of circumradius radius, each triangle split in four level times, the new
// vertices pushed out to the sphere: 20 * 4^level triangles.
inline TriMesh referenceIcosphere(double radius, int level) {
    TriMesh mesh;
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    const double v[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                             {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                             {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    for (const auto& p : v)
        mesh.positions.push_back(radius * glm::normalize(Vec3(p[0], p[1], p[2])));
    mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < level; ++l) {
        std::map<std::pair<int, int>, int> middle;
        auto mid = [&](int a, int b) {
            const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
            const auto it = middle.find(key);
            if (it != middle.end()) return it->second;
            const Vec3 p = radius * glm::normalize(mesh.positions[a] + mesh.positions[b]);
            mesh.positions.push_back(p);
            const int index = static_cast<int>(mesh.positions.size()) - 1;
            middle.emplace(key, index);
            return index;
        };
        std::vector<std::array<std::int32_t, 3>> next;
        for (const auto& t : mesh.triangles) {
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({t[1], bc, ab});
            next.push_back({t[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        mesh.triangles = std::move(next);
    }
    orientOutward(mesh);
    return mesh;
}

// [SECTION] Triangle overlap

// Whether two triangles share at least one point (touching counts), by the separating-axis
// test: they are disjoint exactly when their projections on one of the 17 candidate axes are
// disjoint: the two normals, the 9 cross products of an edge of each, and the 6 in-plane edge
// normals (which decide coplanar triangles). Axes of (nearly) zero length are skipped.
inline bool trianglesOverlap(const Vec3* a, const Vec3* b) {
    const Vec3 ea[3] = {a[1] - a[0], a[2] - a[1], a[0] - a[2]};
    const Vec3 eb[3] = {b[1] - b[0], b[2] - b[1], b[0] - b[2]};
    const Vec3 na = glm::cross(ea[0], ea[1]);
    const Vec3 nb = glm::cross(eb[0], eb[1]);
    auto separates = [&](const Vec3& axis) {
        if (glm::dot(axis, axis) < 1e-30) return false;
        double loA = 1e300, hiA = -1e300, loB = 1e300, hiB = -1e300;
        for (int i = 0; i < 3; ++i) {
            const double pa = glm::dot(axis, a[i]);
            const double pb = glm::dot(axis, b[i]);
            loA = std::min(loA, pa);
            hiA = std::max(hiA, pa);
            loB = std::min(loB, pb);
            hiB = std::max(hiB, pb);
        }
        return hiA < loB || hiB < loA;
    };
    if (separates(na) || separates(nb)) return false;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (separates(glm::cross(ea[i], eb[j]))) return false;
    for (int i = 0; i < 3; ++i)
        if (separates(glm::cross(na, ea[i])) || separates(glm::cross(nb, eb[i]))) return false;
    return true;
}

struct RefBox {
    Vec3 lo{1e300}, hi{-1e300};
    void add(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    bool overlaps(const RefBox& o) const {
        return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y &&
               lo.z <= o.hi.z && o.lo.z <= hi.z;
    }
};

// A static mesh in world coordinates with the boxes of its triangles.
struct RefObstacle {
    std::vector<Vec3> positions;
    std::vector<std::array<std::int32_t, 3>> triangles;
    std::vector<RefBox> triangleBoxes;
    RefBox box;
};

inline RefObstacle referenceObstacle(const TriMesh& mesh, const Pose& pose) {
    RefObstacle o;
    for (const Vec3& p : mesh.positions)
        o.positions.push_back(pose.transformPoint(p));
    o.triangles = mesh.triangles;
    for (const auto& t : o.triangles) {
        RefBox b;
        for (int i = 0; i < 3; ++i)
            b.add(o.positions[t[i]]);
        o.triangleBoxes.push_back(b);
        o.box.add(b.lo);
        o.box.add(b.hi);
    }
    return o;
}

// Whether the object (its triangles, at pose) overlaps any obstacle's triangles. scratch holds
// the object's world positions.
inline bool overlapsAt(const TriMesh& object, const Pose& pose,
                       const std::vector<RefObstacle>& obstacles, std::vector<Vec3>& scratch) {
    scratch.resize(object.positions.size());
    RefBox box;
    for (std::size_t i = 0; i < object.positions.size(); ++i) {
        scratch[i] = pose.transformPoint(object.positions[i]);
        box.add(scratch[i]);
    }
    for (const RefObstacle& o : obstacles) {
        if (!box.overlaps(o.box)) continue;
        for (const auto& t : object.triangles) {
            const Vec3 a[3] = {scratch[t[0]], scratch[t[1]], scratch[t[2]]};
            RefBox ta;
            for (const Vec3& p : a)
                ta.add(p);
            if (!ta.overlaps(o.box)) continue;
            for (std::size_t j = 0; j < o.triangles.size(); ++j) {
                if (!ta.overlaps(o.triangleBoxes[j])) continue;
                const auto& s = o.triangles[j];
                const Vec3 b[3] = {o.positions[s[0]], o.positions[s[1]], o.positions[s[2]]};
                if (trianglesOverlap(a, b)) return true;
            }
        }
    }
    return false;
}

// [SECTION] Distances

inline Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = glm::dot(ab, ab);
    const double s = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return a + s * ab;
}

// The distance from p to the triangle abc (its closest point: inside, or on an edge).
inline double pointTriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = glm::cross(b - a, c - a);
    const double n2 = glm::dot(n, n);
    const Vec3 q = p - (glm::dot(p - a, n) / n2) * n;  // p projected on the plane
    const bool inside = glm::dot(glm::cross(b - a, q - a), n) >= 0.0 &&
                        glm::dot(glm::cross(c - b, q - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0.0;
    if (inside) return glm::length(p - q);
    return std::min({glm::length(p - closestOnSegment(p, a, b)),
                     glm::length(p - closestOnSegment(p, b, c)),
                     glm::length(p - closestOnSegment(p, c, a))});
}

// The distance between the segments pq and rs, by minimising over a fine grid and then golden
// section in each parameter: slow, simple, and independent of any closed form.
inline double segmentSegmentDistance(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
    auto along = [&](double a) {  // the distance from p + a (q - p) to rs
        const Vec3 x = p + a * (q - p);
        return glm::length(x - closestOnSegment(x, r, s));
    };
    double best = 0.0, bestValue = along(0.0);
    for (int i = 1; i <= 1000; ++i) {
        const double a = i / 1000.0;
        const double value = along(a);
        if (value < bestValue) bestValue = value, best = a;
    }
    double lo = std::max(0.0, best - 1e-3), hi = std::min(1.0, best + 1e-3);
    const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 100; ++i) {
        const double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo);
        if (along(m1) < along(m2))
            hi = m2;
        else
            lo = m1;
    }
    return std::min(bestValue, along(0.5 * (lo + hi)));
}

// [SECTION] Sampling and bisection

struct ReferenceContact {
    double u = 0.0;  // the motion's parameter of the first overlap
    int segment = 0;
    double t = 0.0;
};

// The first overlap of object along path with the obstacles: samples per segment evenly spaced
// poses (segment by segment, in order), the first overlapping sample bracketed with the last
// free one, then 200 bisection steps in t (to the last bit). Nothing when no sample overlaps.
inline std::optional<ReferenceContact> referenceFirstContact(
    const Polyscrew& path, const TriMesh& object, const std::vector<RefObstacle>& obstacles,
    int samples) {
    std::vector<Vec3> scratch;
    const int m = path.segmentCount();
    if (overlapsAt(object, path.evaluateSegment(0, 0.0), obstacles, scratch))
        return ReferenceContact{0.0, 0, 0.0};
    for (int k = 0; k < m; ++k) {
        for (int i = 1; i <= samples; ++i) {
            const double t = static_cast<double>(i) / samples;
            if (!overlapsAt(object, path.evaluateSegment(k, t), obstacles, scratch)) continue;
            double lo = static_cast<double>(i - 1) / samples, hi = t;
            for (int step = 0; step < 200 && hi - lo > 0.0; ++step) {
                const double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi) break;
                if (overlapsAt(object, path.evaluateSegment(k, mid), obstacles, scratch))
                    hi = mid;
                else
                    lo = mid;
            }
            return ReferenceContact{(k + hi) / m, k, hi};
        }
    }
    return std::nullopt;
}

// [SECTION] Random cases

// A box or a sphere, as the cases use them (FCL builds its own geometry from these).
struct RefShape {
    bool box = true;
    Vec3 size{1.0};       // box: full side lengths
    double radius = 0.5;  // sphere
    int level = 1;        // sphere: icosphere subdivision
    TriMesh mesh() const { return box ? referenceBox(size) : referenceIcosphere(radius, level); }
};

// A moving shape along a polyscrew through keyPoses (open) among obstacles.
struct ContactCase {
    RefShape object;
    std::vector<Pose> keyPoses;
    std::vector<RefShape> obstacles;
    std::vector<Pose> obstaclePoses;
};

// How the key poses of a random case differ.
enum class CaseMotion {
    Screw,        // moved 0.5 to 2.5 and turned up to 2 radians: general screws
    Translation,  // moved, not turned: b = 0
    Rotation,     // turned in place, up to 2 radians: d = 0, the axis through the origin
};

// A random case: 2 to 4 key poses (keyPoses 0; with 2, a single screw) as motion says, a box
// (sides 0.4 to 1.6) or a sphere (radius 0.3 to 0.8) moving, 1 to 3 obstacles placed near the
// path (so that about half the cases touch), none touching the object at the start.
// obstacleBoxesOnly: obstacles are boxes (as FCL's comparison uses them).
inline ContactCase randomContactCase(Random& random, int keyPoses = 0,
                                     bool obstacleBoxesOnly = false,
                                     CaseMotion motion = CaseMotion::Screw) {
    auto shape = [&](bool boxOnly) {
        RefShape s;
        s.box = boxOnly || random.uniform(0, 1) < 0.5;
        s.size = random.vec(0.4, 1.6);
        s.radius = random.uniform(0.3, 0.8);
        s.level = random.uniform(0, 1) < 0.5 ? 1 : 2;
        return s;
    };
    auto extent = [](const RefShape& s) { return s.box ? 0.5 * glm::length(s.size) : s.radius; };
    for (;;) {
        ContactCase c;
        c.object = shape(false);
        const int n = keyPoses > 0 ? keyPoses : 2 + static_cast<int>(random.uniform(0, 3));
        Pose pose = Pose::fromPositionRotation(random.vec(-1, 1), random.quat());
        c.keyPoses.push_back(pose);
        for (int i = 1; i < n; ++i) {
            const Vec3 axis = random.unitVec();
            const double angle = random.uniform(0.0, 2.0), distance = random.uniform(0.5, 2.5);
            const Quat turn = axisAngle(axis, motion == CaseMotion::Translation ? 0.0 : angle);
            const Vec3 step = random.unitVec() * (motion == CaseMotion::Rotation ? 0.0 : distance);
            pose = Pose::fromPositionRotation(pose.O + step, turn * pose.rotation());
            c.keyPoses.push_back(pose);
        }
        const Polyscrew path(c.keyPoses, false);
        const int obstacles = 1 + static_cast<int>(random.uniform(0, 3));
        for (int j = 0; j < obstacles; ++j) {
            RefShape s = shape(obstacleBoxesOnly);
            const Vec3 near = path.evaluate(random.uniform(0.2, 1.0)).O;
            const double reach = extent(c.object) + extent(s);
            // Turning in place, only the corners sweep: obstacles within the reach of the
            // bounding spheres, neither centre inside the other's sphere (so that neither shape
            // holds the other); the start is checked triangle by triangle below.
            const double distance =
                motion == CaseMotion::Rotation
                    ? random.uniform(std::max(extent(c.object), extent(s)), reach)
                    : random.uniform(0.3, 1.3) * reach;
            c.obstacles.push_back(s);
            c.obstaclePoses.push_back(
                Pose::fromPositionRotation(near + random.unitVec() * distance, random.quat()));
        }
        // No obstacle touching the object's start: apart by their bounding spheres, or (turning
        // in place) by their triangles.
        bool free = true;
        std::vector<RefObstacle> placed;
        for (std::size_t j = 0; j < c.obstacles.size(); ++j) {
            free = free && (motion == CaseMotion::Rotation ||
                            glm::length(c.obstaclePoses[j].O - c.keyPoses[0].O) >
                                extent(c.object) + extent(c.obstacles[j]));
            placed.push_back(referenceObstacle(c.obstacles[j].mesh(), c.obstaclePoses[j]));
        }
        std::vector<Vec3> scratch;
        if (free && motion == CaseMotion::Rotation)
            free = !overlapsAt(c.object.mesh(), c.keyPoses[0], placed, scratch);
        if (free) return c;
    }
}

}  // namespace motionlab::test
