// The OpenVDB half of the sweep (sweep_vdb.cpp, the only file that includes OpenVDB): the union
// of the object's level sets at the sample poses, its boundary, volume and area.
#pragma once

#include <span>

#include "geometry/sweep.h"

namespace motionlab::detail {

// The sweep of object over poses (at least one), with valid settings and a checked voxel count.
// Fills every field of the result (the error when the object encloses no voxel). Never throws.
SweepResult sweepLevelSets(const TriMesh& object, std::span<const Pose> poses,
                           const SweepSettings& settings, const SweepProgress& progress);

}  // namespace motionlab::detail
