// warp: the preset's Twister mesh moved by its handles (docs/twister.md), written as OBJ.
#include "commands.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli.h"
#include "geometry/obj_file.h"
#include "geometry/twister.h"
#include "output.h"
#include "preset/atomic_file.h"
#include "preset/scene_meshes.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

int runWarp(const Arguments& args, std::ostream& out, std::ostream& err) {
    const auto obj = args.options.find("obj");
    if (obj == args.options.end() || obj->second.empty())
        throw UsageError("--obj OUT.obj is required: the file the warped mesh is written to");
    const std::string objPath = obj->second;
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->twister) {
        err << "error: " << presetLabel(args)
            << ": twister: missing section; warp needs a mesh and its handles (docs/twister.md)\n";
        return kExitUsage;
    }
    const std::optional<SceneMeshes> scene = loadMeshes(args, *preset, err);
    if (!scene) return kExitUsage;

    const TwisterSpec& twister = *preset->twister;
    TwisterWarp warp;
    const std::vector<TwisterHandle> handles = twisterHandles(twister);
    if (const std::optional<FieldError> error = warp.assign(handles)) {  // validated on load
        err << "error: " << presetLabel(args) << ": twister." << error->toString() << '\n';
        return kExitUsage;
    }
    TriMesh mesh = scene->twister;
    warp.apply(mesh.positions, mesh.positions);

    std::size_t moved = 0;
    double maxDisplacement = 0.0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Vec3& before = scene->twister.positions[i];
        if (mesh.positions[i] == before) continue;
        ++moved;
        maxDisplacement = std::max(maxDisplacement, glm::length(mesh.positions[i] - before));
    }

    const std::string comment = "Warped by motionlab-cli warp: " + presetLabel(args) + ", " +
                                std::to_string(handles.size()) +
                                (handles.size() == 1 ? " handle" : " handles");
    if (const std::optional<std::string> failure =
            replaceFileAtomically(objPath, objText(mesh, comment))) {
        err << "error: " << objPath << ": cannot write the warped mesh: " << *failure << '\n';
        return kExitUsage;
    }

    std::string text = "{\"vertices\":";
    text += std::to_string(mesh.positions.size());
    text += ",\"triangles\":";
    text += std::to_string(mesh.triangles.size());
    text += ",\"handles\":";
    text += std::to_string(handles.size());
    text += ",\"moved\":";
    text += std::to_string(moved);
    text += ",\"max_displacement\":";
    appendNumber(text, maxDisplacement);
    text += "}\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "The mesh is twister.mesh (a shape, or an OBJ file read relative to the preset's folder,\n"
    "the working folder for -), each vertex moved by the warp of twister.handles: a handle\n"
    "grabbed at pose G and moved to pose H turns and slides the space near its grab point by\n"
    "the screw H G^-1, fading to nothing at its radius (docs/twister.md). The warped mesh is\n"
    "written to OUT.obj (replacing it atomically), the same triangles in the same order.\n\n"
    "output: {\"vertices\":N,\"triangles\":T,\"handles\":H,\"moved\":M,\"max_displacement\":D}\n"
    "M counts the vertices the warp moved, D is the largest distance one moved.\n";

}  // namespace

Command warpCommand() {
    return {
        .name = "warp",
        .summary = "the preset's twister mesh warped by its handles, written as OBJ",
        .options = {{"obj", "OUT.obj", "the file the warped mesh is written to (required)"}},
        .handler = runWarp,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
