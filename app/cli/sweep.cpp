// sweep: the volume the preset's moving object sweeps along the motion eval samples, its area,
// and optionally its boundary as an OBJ file (docs/sweep.md).
#include <cstdio>
#include <optional>
#include <ostream>
#include <string>

#include "cli.h"
#include "commands.h"
#include "geometry/obj_file.h"
#include "geometry/sweep.h"
#include "motion/motion.h"
#include "motion_options.h"
#include "output.h"
#include "preset/atomic_file.h"
#include "preset/scene_meshes.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// The sweep's error with the field the user sets: --voxel for the voxel's problems, the
// preset's motion.object for the mesh's.
std::string fieldError(const std::string& error) {
    if (error.starts_with("voxel: ")) return "--voxel: " + error.substr(7);
    if (error.starts_with("adaptivity: ")) return "--adaptivity: " + error.substr(12);
    if (error.starts_with("object: ")) return "motion.object: " + error.substr(8);
    return error;
}

int runSweep(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<double> voxel = numberOption(args, "voxel", 0.0, 1e300);
    if (!voxel) throw UsageError("--voxel H is required: the voxel's edge, in world units");
    if (!(*voxel > 0.0)) throw UsageError("--voxel must be > 0, got " + text::formatNumber(*voxel));
    const std::optional<double> adaptivity = numberOption(args, "adaptivity", 0.0, 1.0);
    SweepMethod method = SweepMethod::ResampleObject;
    if (hasOption(args, "method")) {
        const std::string& name = args.options.find("method")->second;
        if (name == "mesh")
            method = SweepMethod::MeshPerSample;
        else if (name != "resample")
            throw UsageError("--method must be resample or mesh, got \"" + name + "\"");
    }
    const SubdivisionOverrides overrides = readOverrides(args);
    std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->hasMotion()) {
        err << "error: " << presetLabel(args)
            << ": has no motion section: sweep needs a moving object's motion\n";
        return kExitUsage;
    }
    applyOverrides(overrides, preset->motion, err);
    if (!withinLimits(args, preset->motion, err)) return kExitUsage;
    const std::optional<SceneMeshes> scene = loadMeshes(args, *preset, err);
    if (!scene) return kExitUsage;

    Motion motion;
    motion.update(preset->motion);
    SweepSettings settings;
    settings.voxel = *voxel;
    settings.adaptivity = adaptivity.value_or(0.0);
    settings.method = method;
    SweepResult result;
    {
        ProgressBar bar(err, "sweep");
        result = sweepVolume(scene->object, motion.path(), settings,
                             [&bar](double fraction) { return bar(fraction); });
    }
    if (!result.ok()) {
        err << "error: " << presetLabel(args) << ": " << fieldError(result.error) << '\n';
        return kExitUsage;
    }

    if (hasOption(args, "obj")) {
        const std::string file = args.options.find("obj")->second;
        const std::string comment = "the region swept by " + presetLabel(args) +
                                    "'s object at voxel " + text::formatNumber(*voxel);
        if (const std::optional<std::string> failure =
                replaceFileAtomically(file, objText(*result.boundary, comment))) {
            err << "error: cannot write " << file << ": " << *failure << '\n';
            return kExitFailure;
        }
    }

    std::string text = "{\"volume\":";
    appendNumber(text, result.volume);
    text += ",\"area\":";
    appendNumber(text, result.area);
    text += ",\"triangles\":";
    text += std::to_string(result.boundary->triangles.size());
    text += ",\"samples\":";
    text += std::to_string(result.samples);
    text += ",\"voxel\":";
    appendNumber(text, result.voxel);
    text += "}\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "The motion is the one eval samples: the preset's scheme (or --scheme) applied to its key\n"
    "poses, the polyscrew through the refined poses (screws, or lerp + slerp for\n"
    "motion.interpolation \"decoupled\"). The moving object is motion.object (the dart when\n"
    "unset); it must be a closed mesh (faces that cancel in pairs, such as the dart's fin, bound\n"
    "no volume and are dropped). The object is placed at sample poses close enough that no point\n"
    "of it moves more than half a voxel between two, and the union of its level sets (OpenVDB)\n"
    "is measured. Refused (exit 2): more than 1,000,000 samples or 134,217,728 voxels in the\n"
    "sweep's bounding box; the message names the voxel that fits.\n\n"
    "output: {\"volume\":V,\"area\":A,\"triangles\":N,\"samples\":S,\"voxel\":H}\n"
    "volume and area of the level set (tools::levelSetVolume, levelSetArea), triangles of the\n"
    "boundary mesh, samples the poses unioned. With --obj the boundary is written as an OBJ file\n"
    "(outward, counter-clockwise triangles), replaced atomically. A progress bar is drawn on\n"
    "standard error when it is a terminal and the sweep runs longer than a second.\n";

}  // namespace

Command sweepCommand() {
    return {
        .name = "sweep",
        .summary = "the volume and area the moving object sweeps along the motion",
        .options = withSubdivisionOptions({
            {"voxel", "H", "the voxel's edge, in world units (required; > 0)"},
            {"obj", "OUT.obj", "also write the swept region's boundary as an OBJ file"},
            {"adaptivity", "A", "merge the boundary's flat regions, from 0 (none, default) to 1"},
            {"method", "NAME",
             "resample (default: the object's level set resampled, fast) or mesh (a level set "
             "of the placed mesh at each sample: exact distances, within 1 % where sharp edges "
             "turn, 2 to 5 times slower)"},
        }),
        .handler = runSweep,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
