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
// own coordinates) moves more than maxStep between two consecutive samples. The bound is exact
// per segment: a point at distance rho from the screw axis moves along a helix of length
// sqrt((rho b)^2 + d^2) t over [0, t], rho bounded by the object's extent about the axis.
// Reuses poses' capacity.
void sweepPoses(const Polyscrew& path, const TriMesh& object, double maxStep,
                std::vector<Pose>& poses);
// How many poses sweepPoses gives, without making them (to refuse an absurd request before
// allocating). Saturates at SIZE_MAX.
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

// Called from the calling thread with the fraction done in [0, 1], at least once per sample and
// once at the end; returning false cancels the sweep soon after (the result is cancelled).
using SweepProgress = std::function<bool(double fraction)>;

// The region the object (its own coordinates) sweeps along path. Errors instead of results:
// invalid settings, an empty object, or more than kMaxSweepVoxels voxels in the bounding box of
// the sweep (the error names the voxel count and the voxel that fits). Never throws.
SweepResult sweepVolume(const TriMesh& object, const Polyscrew& path, const SweepSettings& settings,
                        const SweepProgress& progress = {});

}  // namespace motionlab
