#include "preset/scene_meshes.h"

namespace motionlab {

// STUB: implemented by the mesh part (issue 12).
SceneMeshesResult buildSceneMeshes(const Preset&, const std::filesystem::path&,
                                   const std::string&) {
    return {};
}

}  // namespace motionlab
