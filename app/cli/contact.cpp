// contact: the first contact of the preset's moving object with its obstacles along the motion
// that eval samples, or every contact interval's start with --all (docs/contact.md).
#include "commands.h"

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "cli.h"
#include "geometry/contact.h"
#include "motion/motion.h"
#include "motion_options.h"
#include "output.h"
#include "preset/scene_meshes.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

using text::appendNumber;

// "u":U,"segment":k,...,"normal":[x,y,z], the fields of one contact after "hit".
void appendContactFields(std::string& text, const Contact& c) {
    text += "\"u\":";
    appendNumber(text, c.u);
    text += ",\"segment\":";
    text += std::to_string(c.segment);
    text += ",\"t\":";
    appendNumber(text, c.t);
    text += ",\"kind\":";
    appendString(text, contactKindName(c.kind));
    text += ",\"obstacle\":";
    text += std::to_string(c.obstacle);
    text += ",\"feature\":[";
    text += std::to_string(c.feature[0]);
    text += ',';
    text += std::to_string(c.feature[1]);
    text += "],\"point\":";
    // + 0: a coordinate that is -0 (a sign flip of 0) is written as 0.
    appendVec3(text, c.point + Vec3(0.0));
    text += ",\"normal\":";
    appendVec3(text, c.normal + Vec3(0.0));
}

int runContact(const Arguments& args, std::ostream& out, std::ostream& err) {
    const bool all = hasOption(args, "all");
    const SubdivisionOverrides overrides = readOverrides(args);
    std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    if (!preset->hasMotion()) {
        err << "error: " << presetLabel(args)
            << ": has no motion section: contact needs a moving object's motion\n";
        return kExitUsage;
    }
    if (preset->motion.interpolation != Interpolation::Screw) {
        err << "error: " << presetLabel(args) << ": motion.interpolation: contact needs screw "
            << "motions, got \"" << interpolationName(preset->motion.interpolation)
            << "\" (lerp + slerp has no helices)\n";
        return kExitUsage;
    }
    applyOverrides(overrides, preset->motion, err);
    if (!withinLimits(args, preset->motion, err)) return kExitUsage;
    const std::optional<SceneMeshes> scene = loadMeshes(args, *preset, err);
    if (!scene) return kExitUsage;
    const SceneMeshes& meshes = *scene;

    Motion motion;
    motion.update(preset->motion);
    ObstacleSet obstacles;
    obstacles.assign(meshes.obstacles, meshes.poses);
    ContactSolver solver;
    std::vector<Contact> contacts;
    if (all) {
        contacts = solver.allContacts(motion.path(), meshes.object, obstacles);
    } else if (const std::optional<Contact> first =
                   solver.firstContact(motion.path(), meshes.object, obstacles)) {
        contacts.push_back(*first);
    }

    std::string text;
    if (all) {
        text += "{\"contacts\":[";
        for (std::size_t i = 0; i < contacts.size(); ++i) {
            text += i == 0 ? "\n{" : ",\n{";
            appendContactFields(text, contacts[i]);
            text += '}';
        }
        text += contacts.empty() ? "]}\n" : "\n]}\n";
    } else if (contacts.empty()) {
        text += "{\"hit\":false}\n";
    } else {
        text += "{\"hit\":true,";
        appendContactFields(text, contacts.front());
        text += "}\n";
    }
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "The motion is the one eval samples: the preset's scheme (or --scheme) applied to its key\n"
    "poses, the polyscrew through the refined poses; u is eval's u. The moving object is\n"
    "motion.object (the dart when unset), the obstacles scene.obstacles; OBJ files are read\n"
    "relative to the preset's folder (the working folder for -). The motion must use screws\n"
    "(motion.interpolation \"decoupled\" is refused). Without obstacles there is no contact.\n\n"
    "output: {\"hit\":true,\"u\":u,\"segment\":k,\"t\":t,\"kind\":\"vertex-face\"|\"face-vertex\""
    "|\"edge-edge\",\n"
    "        \"obstacle\":j,\"feature\":[i1,i2],\"point\":[x,y,z],\"normal\":[x,y,z]}, or "
    "{\"hit\":false}\n"
    "The first contact: segment k of the refined polyscrew, t in [0, 1] within it, u = (k+t)/m.\n"
    "feature: vertex-face (moving vertex, obstacle triangle), face-vertex (moving triangle,\n"
    "obstacle vertex), edge-edge (moving edge, obstacle edge). point and normal are in world\n"
    "coordinates at the contact. A motion that starts touching reports u = 0.\n\n"
    "With --all: {\"contacts\":[{\"u\":u,\"segment\":k, ...}, ...]}, the start of every contact\n"
    "interval in order of u, each with the fields above but \"hit\" ([] when there is none).\n";

}  // namespace

Command contactCommand() {
    return {
        .name = "contact",
        .summary = "the first contact of the moving object with the obstacles along the motion",
        .options = withSubdivisionOptions(
            {{"all", "",
              "list the start of every contact interval, in order, not only the first"}}),
        .handler = runContact,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
