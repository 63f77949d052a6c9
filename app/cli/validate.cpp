// validate: whether a preset loads, and what it holds.
#include "commands.h"

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>

#include "cli.h"
#include "motion_options.h"
#include "output.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// "3 bugs (1 controlled, 2 sumo), a ring of radius 15, 2 trees": what validate says of a bug
// world.
std::string describeBugs(const BugWorldSpec& bugs) {
    std::string text = std::to_string(bugs.bugs.size());
    text += bugs.bugs.size() == 1 ? " bug" : " bugs";
    std::string kinds;
    for (const Behavior behavior : kBehaviors) {
        const auto count = std::count_if(bugs.bugs.begin(), bugs.bugs.end(),
                                         [&](const BugSpec& b) { return b.behavior == behavior; });
        if (count == 0) continue;
        kinds += kinds.empty() ? "" : ", ";
        kinds += std::to_string(count);
        kinds += ' ';
        kinds += behaviorName(behavior);
    }
    if (!kinds.empty()) {
        text += " (";
        text += kinds;
        text += ')';
    }
    if (bugs.ring) {
        text += ", a ring of radius ";
        appendNumber(text, bugs.ring->radius);
    }
    text += ", ";
    text += std::to_string(bugs.trees.size());
    text += bugs.trees.size() == 1 ? " tree" : " trees";
    return text;
}

// "; a box and 3 obstacles (1,236 triangles)": what validate says of the shapes, or nothing when
// the preset names none.
std::string describeShapes(const Preset& preset, const SceneMeshes& meshes) {
    if (!preset.object && !preset.scene) return {};
    std::size_t triangles = preset.object ? meshes.object.triangles.size() : 0;
    for (const TriMesh& mesh : meshes.obstacles)
        triangles += mesh.triangles.size();
    std::string text = "; ";
    if (preset.object) {
        text += "a ";
        text += shapeKindName(preset.object->kind);
        text += " object and ";
    }
    text += std::to_string(meshes.obstacles.size());
    text += meshes.obstacles.size() == 1 ? " obstacle (" : " obstacles (";
    text += std::to_string(triangles);
    text += " triangles)";
    return text;
}

// "; a twister of a sphere (642 vertices) and 2 handles": what validate says of the twister
// section, or nothing when the preset has none.
std::string describeTwister(const Preset& preset, const SceneMeshes& meshes) {
    if (!preset.twister) return {};
    std::string text = "; a twister of a ";
    text += shapeKindName(preset.twister->mesh.kind);
    text += " (";
    text += std::to_string(meshes.twister.positions.size());
    text += " vertices) and ";
    const std::size_t handles = preset.twister->handles.size();
    text += std::to_string(handles);
    text += handles == 1 ? " handle" : " handles";
    return text;
}

int runValidate(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    // The meshes too: a missing or malformed OBJ file makes the preset unusable.
    const std::optional<SceneMeshes> scene = loadMeshes(args, *preset, err);
    if (!scene) return kExitUsage;
    const std::string shapes = describeShapes(*preset, *scene) + describeTwister(*preset, *scene);
    if (!preset->hasMotion()) {
        std::string text = presetLabel(args);
        text += ": valid, no motion";
        if (preset->bugs) {
            text += ", ";
            text += describeBugs(*preset->bugs);
        }
        text += shapes;
        text += '\n';
        return write(out, err, text) ? kExitOk : kExitFailure;
    }
    const MotionSpec& m = preset->motion;
    const SubdivisionSettings& settings = m.subdivision;
    std::string scheme(schemeName(settings.scheme));
    if (settings.scheme == Scheme::JSpline) {
        scheme += " (s ";
        appendNumber(scheme, settings.s);
        scheme += ')';
    }
    if (settings.scheme != Scheme::Polyscrew)
        scheme += ", " + std::to_string(settings.levels) + " levels";
    std::string text = presetLabel(args) + ": valid, " + std::to_string(m.keyPoses.size()) +
                       " key poses, " + (m.closed ? "closed" : "open") + ", " +
                       std::string(interpolationName(m.interpolation)) + ", " + scheme;
    if (preset->bugs) {
        text += "; and ";
        text += describeBugs(*preset->bugs);
    }
    text += shapes;
    text += "\n";
    return write(out, err, text) ? kExitOk : kExitFailure;
}

}  // namespace

Command validateCommand() {
    return {
        .name = "validate",
        .summary = "check a preset; exit 0 when valid, 2 with the error otherwise",
        .options = {},
        .handler = runValidate,
    };
}

}  // namespace motionlab::cli
