#include "preset/scene_meshes.h"

#include <algorithm>
#include <map>
#include <new>
#include <utility>

#include "text/format.h"

namespace motionlab {

namespace {

// Builds shapes, reading each OBJ file (by its resolved path and scale) once.
class MeshBuilder {
  public:
    explicit MeshBuilder(const std::filesystem::path& baseFolder) : baseFolder_(baseFolder) {}

    const MeshBuildResult& build(const ShapeSpec& shape) {
        if (shape.kind != ShapeKind::Mesh) {
            single_ = buildMesh(shape, baseFolder_);
            return single_;
        }
        const std::filesystem::path file = std::filesystem::path(shape.mesh).is_absolute()
                                               ? std::filesystem::path(shape.mesh)
                                               : baseFolder_ / shape.mesh;
        const auto key =
            std::make_pair(file.lexically_normal().string(), shape.scale.value_or(1.0));
        auto it = files_.find(key);
        if (it == files_.end()) it = files_.emplace(key, buildMesh(shape, baseFolder_)).first;
        return it->second;
    }
    int filesRead() const { return static_cast<int>(files_.size()); }

  private:
    std::filesystem::path baseFolder_;
    MeshBuildResult single_;
    std::map<std::pair<std::string, double>, MeshBuildResult> files_;
};

}  // namespace

SceneMeshesResult buildSceneMeshes(const Preset& preset, const std::filesystem::path& baseFolder,
                                   const std::string& fileLabel) {
    SceneMeshesResult result;
    try {
        MeshBuilder builder(baseFolder);
        SceneMeshes meshes;
        std::vector<std::string> warned;  // OBJ files whose warnings are already reported
        const auto take = [&](const ShapeSpec& shape, const std::string& path,
                              TriMesh& out) -> bool {
            if (const std::optional<FieldError> e = validate(shape)) {
                result.error =
                    PresetDiagnostic{fileLabel, text::joinPath(path, e->field), e->message};
                return false;
            }
            const MeshBuildResult& built = builder.build(shape);
            const std::string field =
                shape.kind == ShapeKind::Mesh ? text::childPath(path, "mesh") : path;
            if (!built.ok()) {
                result.error = PresetDiagnostic{fileLabel, field, built.error};
                return false;
            }
            if (!built.warnings.empty() &&
                std::find(warned.begin(), warned.end(), built.file) == warned.end()) {
                warned.push_back(built.file);
                for (const std::string& w : built.warnings)
                    result.warnings.push_back(PresetDiagnostic{fileLabel, field, w});
            }
            out = *built.mesh;
            return true;
        };
        if (preset.object) {
            if (!take(*preset.object, "motion.object", meshes.object)) {
                result.objFilesRead = builder.filesRead();
                return result;
            }
        } else {
            meshes.object = makeDart(1.0);
        }
        if (preset.scene) {
            const std::vector<ObstacleSpec>& obstacles = preset.scene->obstacles;
            meshes.obstacles.resize(obstacles.size());
            meshes.poses.reserve(obstacles.size());
            for (std::size_t i = 0; i < obstacles.size(); ++i) {
                const std::string path = text::elementPath("scene.obstacles", i);
                if (!take(obstacles[i].shape, path, meshes.obstacles[i])) {
                    result.objFilesRead = builder.filesRead();
                    return result;
                }
                meshes.poses.push_back(obstacles[i].pose());
            }
        }
        if (preset.twister && !take(preset.twister->mesh, "twister.mesh", meshes.twister)) {
            result.objFilesRead = builder.filesRead();
            return result;
        }
        result.meshes = std::move(meshes);
        result.objFilesRead = builder.filesRead();
    } catch (const std::bad_alloc&) {
        result.meshes.reset();
        result.error = PresetDiagnostic{fileLabel, "", "out of memory while building the meshes"};
    } catch (...) {
        result.meshes.reset();
        result.error = PresetDiagnostic{fileLabel, "", "internal error while building the meshes"};
    }
    return result;
}

}  // namespace motionlab
