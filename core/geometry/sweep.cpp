// Swept volumes: the settings, the sample poses and the checks made before anything large is
// allocated. The level sets themselves are in sweep_vdb.cpp, the only file that sees OpenVDB.
#include "geometry/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <new>
#include <tuple>

#include "geometry/sweep_vdb.h"
#include "math/quaternion.h"
#include "motion/limits.h"
#include "text/format.h"

namespace motionlab {

namespace {

bool finite(double x) {
    return std::isfinite(x);
}

// The length of the longest path any vertex of the object takes along segment k, t in [0, 1].
// Screw: the vertex p (world, at the segment's start) moves on a helix at the constant speed
// |omega x p + v| = sqrt((rho b)^2 + d^2), rho its distance from the axis. The speed is a convex
// function of p, so over the vertices' convex hull it is largest at a vertex.
// Decoupled: the origin moves on a straight line and the frame turns at a constant rate, so a
// vertex at distance r from the object's origin travels at most |delta c| + angle * r.
double longestPath(const Polyscrew& path, const TriMesh& object, int k) {
    const std::vector<Pose>& keys = path.keyPoses();
    const std::size_t n = keys.size();
    const Pose& a = keys[static_cast<std::size_t>(k)];
    const Pose& b = keys[(static_cast<std::size_t>(k) + 1) % n];
    if (path.interpolation() == Interpolation::Decoupled) {
        double rMax = 0.0;
        for (const Vec3& p : object.positions)
            rMax = std::max(rMax, glm::length(p));
        const double angle = 2.0 * makeSlerpArc(a.rotation(), b.rotation()).omega;
        return glm::length(b.O - a.O) + angle * rMax;
    }
    const Screw& screw = path.screw(k);
    double longest = 0.0;
    for (const Vec3& local : object.positions) {
        const Vec3 p = a.transformPoint(local);
        longest = std::max(longest, glm::length(glm::cross(screw.omega, p) + screw.v));
    }
    return longest;
}

// Samples of one segment: ceil(length / maxStep), at least 1, saturating at SIZE_MAX.
std::size_t segmentSamples(double length, double maxStep) {
    const double n = std::ceil(length / maxStep);
    if (!(n < 1e18)) return std::numeric_limits<std::size_t>::max();
    return std::max<std::size_t>(1, static_cast<std::size_t>(n));
}

std::size_t saturatingAdd(std::size_t a, std::size_t b) {
    return a > std::numeric_limits<std::size_t>::max() - b ? std::numeric_limits<std::size_t>::max()
                                                           : a + b;
}

// The voxels of the box lo..hi grown by the band on every side, as a double (no overflow).
double voxelCount(const Box3& box, double voxel, int halfWidth) {
    double count = 1.0;
    for (int axis = 0; axis < 3; ++axis) {
        const double extent = box.hi[axis] - box.lo[axis];
        count *= std::floor(extent / voxel) + 2.0 * (halfWidth + 1) + 1.0;
    }
    return count;
}

// The smallest voxel, found by bisection, at which box holds at most limit voxels.
double voxelThatFits(const Box3& box, double voxel, int halfWidth, double limit) {
    double lo = voxel, hi = voxel;
    while (voxelCount(box, hi, halfWidth) > limit && hi < 1e300)
        hi *= 2.0;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (voxelCount(box, mid, halfWidth) > limit ? lo : hi) = mid;
    }
    return hi;
}

// The object as a solid: its triangles without the pairs that cancel (the same three vertices in
// opposite orders: a flat sheet with both faces, such as the dart's fin, which bounds no volume),
// or the error naming an edge that shows it open (an edge of an odd number of triangles).
std::string solidTriangles(const TriMesh& object, TriMesh& solid) {
    using Key = std::array<std::int32_t, 4>;  // sorted vertices, then +1 or -1 for the order
    // A triangle with a repeated vertex bounds nothing either.
    std::vector<std::array<std::int32_t, 3>> triangles;
    triangles.reserve(object.triangles.size());
    for (const std::array<std::int32_t, 3>& t : object.triangles)
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) triangles.push_back(t);
    std::vector<Key> keys;
    keys.reserve(triangles.size());
    for (const std::array<std::int32_t, 3>& t : triangles) {
        std::array<std::int32_t, 3> s = t;
        // The order's parity: even rotations of (a, b, c) keep it, a swap flips it.
        int parity = 1;
        if (s[0] > s[1]) std::swap(s[0], s[1]), parity = -parity;
        if (s[1] > s[2]) std::swap(s[1], s[2]), parity = -parity;
        if (s[0] > s[1]) std::swap(s[0], s[1]), parity = -parity;
        keys.push_back({s[0], s[1], s[2], parity});
    }
    std::vector<std::size_t> order(keys.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::tie(keys[a][0], keys[a][1], keys[a][2]) <
               std::tie(keys[b][0], keys[b][1], keys[b][2]);
    });
    solid.positions = object.positions;
    solid.triangles.clear();
    solid.edges.clear();
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        int net = 0;
        while (j < order.size() && keys[order[j]][0] == keys[order[i]][0] &&
               keys[order[j]][1] == keys[order[i]][1] && keys[order[j]][2] == keys[order[i]][2])
            net += keys[order[j++]][3];
        // What is left after the opposite orders cancel: |net| triangles of one order.
        for (std::size_t k = i; k < j; ++k) {
            if (net == 0) break;
            if (keys[order[k]][3] * net > 0) {
                solid.triangles.push_back(triangles[order[k]]);
                net -= keys[order[k]][3];
            }
        }
        i = j;
    }
    solid.deriveEdges();
    std::vector<std::array<std::int32_t, 2>> uses;
    uses.reserve(solid.triangles.size() * 3);
    for (const std::array<std::int32_t, 3>& t : solid.triangles)
        for (int k = 0; k < 3; ++k)
            uses.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    std::sort(uses.begin(), uses.end());
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j] == uses[i])
            ++j;
        if ((j - i) % 2 != 0)
            return "object: the mesh is not closed: its edge from vertex " +
                   std::to_string(uses[i][0]) + " to vertex " + std::to_string(uses[i][1]) +
                   " borders " + std::to_string(j - i) +
                   " triangle(s); a swept volume needs a closed mesh (an open sheet sweeps a "
                   "surface, not a volume)";
        i = j;
    }
    if (solid.triangles.empty())
        return "object: the mesh encloses no volume (its faces cancel in pairs)";
    return "";
}

std::string number(double x) {
    return text::formatNumber(x);
}

// x rounded up to three significant digits, for a voxel a message proposes.
std::string roundedUp(double x) {
    if (!(x > 0.0) || !finite(x)) return number(x);
    const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", std::ceil(x / scale * (1.0 - 1e-12)) * scale);
    return text;
}

}  // namespace

std::string validate(const SweepSettings& settings) {
    if (!finite(settings.voxel) || settings.voxel <= 0.0)
        return "voxel: must be a finite number > 0, got " + number(settings.voxel);
    if (!finite(settings.adaptivity) || settings.adaptivity < 0.0 || settings.adaptivity > 1.0)
        return "adaptivity: must be in [0, 1], got " + number(settings.adaptivity);
    if (settings.halfWidth < 2 || settings.halfWidth > 16)
        return "halfWidth: must be an integer from 2 to 16, got " +
               std::to_string(settings.halfWidth);
    if (!finite(settings.stepVoxels) || settings.stepVoxels <= 0.0 || settings.stepVoxels > 1.0)
        return "stepVoxels: must be in (0, 1], got " + number(settings.stepVoxels);
    return "";
}

std::size_t sweepPoseCount(const Polyscrew& path, const TriMesh& object, double maxStep) {
    if (!finite(maxStep) || maxStep <= 0.0) return std::numeric_limits<std::size_t>::max();
    std::size_t count = 1;
    for (int k = 0; k < path.segmentCount(); ++k)
        count = saturatingAdd(count, segmentSamples(longestPath(path, object, k), maxStep));
    return count;
}

void sweepPoses(const Polyscrew& path, const TriMesh& object, double maxStep,
                std::vector<Pose>& poses) {
    poses.clear();
    if (!finite(maxStep) || maxStep <= 0.0) return;
    if (path.segmentCount() == 0) {
        poses.push_back(path.evaluate(0.0));
        return;
    }
    for (int k = 0; k < path.segmentCount(); ++k) {
        const std::size_t n = segmentSamples(longestPath(path, object, k), maxStep);
        // Key pose k exactly, then the inner samples uniform in t.
        poses.push_back(path.keyPoses()[static_cast<std::size_t>(k)]);
        for (std::size_t j = 1; j < n; ++j)
            poses.push_back(
                path.evaluateSegment(k, static_cast<double>(j) / static_cast<double>(n)));
    }
    poses.push_back(path.closed() ? path.keyPoses().front() : path.keyPoses().back());
}

SweepResult sweepVolume(const TriMesh& object, const Polyscrew& path, const SweepSettings& settings,
                        const SweepProgress& progress) {
    SweepResult result;
    result.voxel = settings.voxel;
    try {
        if (std::string problem = validate(settings); !problem.empty()) {
            result.error = std::move(problem);
            return result;
        }
        if (object.empty() || object.positions.empty()) {
            result.error = "object: the mesh has no triangles";
            return result;
        }
        for (const std::array<std::int32_t, 3>& t : object.triangles) {
            for (std::int32_t i : t) {
                if (i < 0 || static_cast<std::size_t>(i) >= object.positions.size()) {
                    result.error = "object: a triangle's index is out of range";
                    return result;
                }
            }
        }
        for (const Vec3& p : object.positions) {
            if (!finite(p.x) || !finite(p.y) || !finite(p.z)) {
                result.error = "object: a vertex is not finite";
                return result;
            }
        }

        TriMesh solid;
        if (std::string problem = solidTriangles(object, solid); !problem.empty()) {
            result.error = std::move(problem);
            return result;
        }

        const double maxStep = settings.stepVoxels * settings.voxel;
        const std::size_t count = sweepPoseCount(path, object, maxStep);
        if (count > kMaxSweepSamples) {
            // The count scales as 1 / voxel (plus one per segment): scale the voxel accordingly.
            const double fits = settings.voxel * (count == std::numeric_limits<std::size_t>::max()
                                                      ? 1e300
                                                      : static_cast<double>(count) /
                                                            static_cast<double>(kMaxSweepSamples));
            result.error =
                "voxel: the sweep needs " +
                (count == std::numeric_limits<std::size_t>::max() ? std::string("more than 10^18")
                                                                  : std::to_string(count)) +
                " sample poses at voxel " + number(settings.voxel) + ", more than the limit of " +
                std::to_string(kMaxSweepSamples) + "; a voxel of at least " +
                roundedUp(fits * 1.01) + " fits";
            return result;
        }
        std::vector<Pose> poses;
        poses.reserve(count);
        sweepPoses(path, object, maxStep, poses);

        // The bounding box of the sweep: the union of the placed meshes' boxes (the band is added
        // by voxelCount).
        Box3 box;
        for (const Pose& pose : poses)
            for (const Vec3& p : object.positions)
                box.add(pose.transformPoint(p));
        const double voxels = voxelCount(box, settings.voxel, settings.halfWidth);
        if (voxels > static_cast<double>(kMaxSweepVoxels)) {
            const double fits = voxelThatFits(box, settings.voxel, settings.halfWidth,
                                              static_cast<double>(kMaxSweepVoxels));
            result.error = "voxel: the sweep's bounding box holds " + number(std::round(voxels)) +
                           " voxels at voxel " + number(settings.voxel) +
                           ", more than the limit of " + std::to_string(kMaxSweepVoxels) +
                           "; a voxel of at least " + roundedUp(fits) + " fits";
            return result;
        }
        return detail::sweepLevelSets(solid, poses, settings, progress);
    } catch (const std::bad_alloc&) {
        result = SweepResult{};
        result.voxel = settings.voxel;
        result.error = "out of memory while sweeping";
        return result;
    }
}

}  // namespace motionlab
