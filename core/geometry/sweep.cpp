// Swept volumes: sample poses and the sweep (stub until the sweep lands).
#include "geometry/sweep.h"

namespace motionlab {

std::string validate(const SweepSettings&) {
    return "";
}

void sweepPoses(const Polyscrew&, const TriMesh&, double, std::vector<Pose>& poses) {
    poses.clear();
}

std::size_t sweepPoseCount(const Polyscrew&, const TriMesh&, double) {
    return 0;
}

SweepResult sweepVolume(const TriMesh&, const Polyscrew&, const SweepSettings& settings,
                        const SweepProgress&) {
    SweepResult result;
    result.voxel = settings.voxel;
    result.error = "swept volumes are not built yet";
    return result;
}

}  // namespace motionlab
