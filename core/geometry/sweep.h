// Swept volumes (docs/sweep.md): the region a mesh sweeps along a motion, as the union of
// narrow-band level sets of the mesh at sample poses (OpenVDB, behind this interface: only
// sweep_vdb.cpp includes it), its boundary as a triangle mesh, its volume and area.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "motion/polyscrew.h"

namespace motionlab {

// How each sample's level set is made (docs/sweep.md, docs/benchmarks.md):
// ResampleObject builds the object's level set once and samples it (trilinear) at the world
// voxels near the placed object; MeshPerSample runs tools::meshToLevelSet on the placed mesh at
// every sample (exact distances to the triangles, many times slower).
enum class SweepMethod { ResampleObject, MeshPerSample };

struct SweepSettings {
    double voxel = 0.05;      // a voxel's edge, world units; > 0 and finite
    double adaptivity = 0.0;  // of the boundary mesh, in [0, 1]: 0 keeps every voxel's faces
    int halfWidth = 3;        // the narrow band's half-width, in voxels (2 to 16)
    double stepVoxels = 0.5;  // the most any point of the object moves between two
                              // consecutive samples, in voxels (0 < s <= 1)
    SweepMethod method = SweepMethod::ResampleObject;
};

// Sample poses of one sweep at most: 1,000,000 (a pose is 96 bytes; the level sets of a million
// samples take minutes). sweepVolume refuses more, naming the voxel that fits.
inline constexpr std::size_t kMaxSweepSamples = 1'000'000;

// The first problem of the settings ("voxel", "adaptivity", "halfWidth", "stepVoxels"), or "".
std::string validate(const SweepSettings& settings);

// The sample poses of the path, in order of u, both ends included (a closed path's last sample
// is its first pose again), such that no point of the object (its vertices' convex hull, in its
// own coordinates) moves more than maxStep between two consecutive samples. Segment k gets
// ceil(L_k / maxStep) intervals (at least one), uniform in t, key pose k exactly at t = 0. The
// bound is exact per screw segment: a point at distance rho from the axis moves along a helix of
// length sqrt((rho b)^2 + d^2) t over [0, t], and L_k is its largest value over the vertices.
// Decoupled segments: L_k = |delta c| + angle * r_max (r_max from the object's origin). With
// fewer than two key poses: the one pose the path evaluates to. An invalid maxStep (not > 0 and
// finite) gives no poses. Reuses poses' capacity; O(samples + segments * vertices).
void sweepPoses(const Polyscrew& path, const TriMesh& object, double maxStep,
                std::vector<Pose>& poses);
// How many poses sweepPoses gives, without making them (to refuse an absurd request before
// allocating). Saturates at SIZE_MAX, also for an invalid maxStep. O(segments * vertices).
std::size_t sweepPoseCount(const Polyscrew& path, const TriMesh& object, double maxStep);

struct SweepResult {
    std::optional<TriMesh> boundary;  // set on success: the swept region's boundary, outward
    double volume = 0.0;              // of the level set (tools::levelSetVolume)
    double area = 0.0;                // of the level set (tools::levelSetArea)
    int samples = 0;                  // poses unioned
    double voxel = 0.0;               // the voxel used
    bool cancelled = false;           // progress returned false
    std::string error;                // why there is no result ("" when cancelled or ok)
    bool ok() const { return boundary.has_value(); }
};

// Called from the calling thread with the fraction done in [0, 1], non-decreasing: once per
// sample (in bursts, after each chunk of 16 samples per core is unioned) and with 1 at the end;
// returning false cancels the sweep before the next block (the result is cancelled).
using SweepProgress = std::function<bool(double fraction)>;

// The region the object (its own coordinates) sweeps along path. The object must be closed:
// triangles that cancel in pairs (a sheet with both faces, the dart's fin) bound no volume and
// are dropped; an edge of an odd number of triangles is an error. Errors instead of results,
// each starting with its field ("voxel: ", "object: ", ...): invalid settings, an empty, open or
// non-finite object, more than kMaxSweepSamples samples or more than kMaxSweepVoxels voxels in
// the bounding box of the sweep (the error names the count and the voxel that fits), an object
// that encloses no voxel. Thread-safe (sweeps may run on several threads at once; each uses
// TBB's workers). Never throws.
SweepResult sweepVolume(const TriMesh& object, const Polyscrew& path, const SweepSettings& settings,
                        const SweepProgress& progress = {});

}  // namespace motionlab
