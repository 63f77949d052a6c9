// export: the preset's motion or bug world baked into a glTF 2.0 animation (.gltf or .glb)
// and/or a CSV trace, written atomically (core/export, docs/export.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cli.h"
#include "commands.h"
#include "export/export.h"
#include "motion_options.h"
#include "output.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "text/format.h"

namespace motionlab::cli {

namespace {

namespace fs = std::filesystem;

// One file to write: the option that named it, its path and its format.
struct Target {
    std::string_view option;  // "gltf" or "csv"
    std::string file;
    ExportFormat format;
};

std::string_view formatName(ExportFormat format) {
    switch (format) {
        case ExportFormat::Gltf:
            return "gltf";
        case ExportFormat::Glb:
            return "glb";
        case ExportFormat::Csv:
            return "csv";
    }
    return "";
}

// --gltf OUT.gltf|OUT.glb and --csv OUT.csv, checked against their extensions.
std::vector<Target> targets(const Arguments& args) {
    std::vector<Target> result;
    if (const auto it = args.options.find("gltf"); it != args.options.end()) {
        const std::optional<ExportFormat> format = exportFormatFromPath(it->second);
        if (it->second.empty() || !format || *format == ExportFormat::Csv)
            throw UsageError("--gltf must name a .gltf or .glb file, got " +
                             text::quoteForMessage(it->second));
        result.push_back({"gltf", it->second, *format});
    }
    if (const auto it = args.options.find("csv"); it != args.options.end()) {
        const std::optional<ExportFormat> format = exportFormatFromPath(it->second);
        if (it->second.empty() || format != ExportFormat::Csv)
            throw UsageError("--csv must name a .csv file, got " +
                             text::quoteForMessage(it->second));
        result.push_back({"csv", it->second, *format});
    }
    if (result.empty())
        throw UsageError("--gltf OUT.gltf|OUT.glb or --csv OUT.csv is required (or both)");
    return result;
}

// The folder a file is written to must exist: checked before anything is baked.
std::optional<std::string> missingFolder(const std::string& file) {
    const fs::path parent = fs::path(file).parent_path();
    std::error_code ec;
    if (parent.empty() || fs::is_directory(parent, ec)) return std::nullopt;
    if (fs::exists(parent, ec))
        return "cannot write " + file + ": " + parent.string() + " is not a folder";
    return "cannot write " + file + ": the folder " + parent.string() + " does not exist";
}

// The settings' field as the option that sets it ("fps": "--fps"), or empty for a field that
// no option sets.
std::string optionOfField(std::string_view field) {
    for (const std::string_view name : {"fps", "duration", "steps"})
        if (field == name) return "--" + std::string(name);
    return {};
}

// An export's error about its settings ("fps: the motion's 1e+06 s at 1000 samples per second
// are over the limit ..."), as the option that sets them, or nothing for any other error (a
// file that cannot be written).
std::optional<std::string> settingsError(const std::string& error) {
    const std::size_t colon = error.find(": ");
    if (colon == std::string::npos) return std::nullopt;
    const std::string option = optionOfField(std::string_view(error).substr(0, colon));
    if (option.empty()) return std::nullopt;
    return option + error.substr(colon);
}

// {"file":..,"format":..,"content":..,"frames":N,"nodes":N,"bytes":N} ("nodes" for glTF only).
void appendFileLine(std::string& text, const Target& target, ExportContent content,
                    const ExportResult& result) {
    text += "{\"file\":";
    // Paths are the user's text: escaped (invalid UTF-8 replaced) by nlohmann-json.
    text +=
        nlohmann::json(target.file).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    text += ",\"format\":";
    appendString(text, formatName(target.format));
    text += ",\"content\":";
    appendString(text, content == ExportContent::Motion ? "motion" : "bugs");
    text += ",\"frames\":";
    text += std::to_string(result.frames);
    if (target.format != ExportFormat::Csv) {
        text += ",\"nodes\":";
        text += std::to_string(result.nodes);
    }
    text += ",\"bytes\":";
    text += std::to_string(result.bytes.size());
    text += "}\n";
}

int runExport(const Arguments& args, std::ostream& out, std::ostream& err) {
    const std::vector<Target> files = targets(args);
    ExportSettings settings;
    settings.fps = numberOption(args, "fps", kMinExportFps, kMaxExportFps).value_or(settings.fps);
    settings.duration = numberOption(args, "duration", kMinExportDuration, kMaxExportDuration);
    if (hasOption(args, "steps"))
        settings.steps = integerOption(args, "steps", 0, 0, kMaxExportSteps);
    if (settings.steps && settings.duration)
        throw UsageError("--steps and --duration exclude each other");
    settings.keyPoses = !hasOption(args, "no-keyposes");
    settings.obstacles = !hasOption(args, "no-obstacles");
    std::optional<std::string> content;
    if (hasOption(args, "content"))
        content = choiceOption(args, "content", "motion", {"motion", "bugs"});
    if (const std::optional<FieldError> error = validate(settings)) {
        const std::string option = optionOfField(error->field);
        throw UsageError((option.empty() ? error->field : option) + ": " + error->message);
    }
    const SubdivisionOverrides overrides = readOverrides(args);

    std::optional<Preset> preset = load(args, err);
    if (!preset) return kExitUsage;
    // A preset with a motion exports its motion by default, else its bug world.
    settings.content = content ? (*content == "bugs" ? ExportContent::Bugs : ExportContent::Motion)
                               : defaultExportContent(*preset);
    const bool motion = settings.content == ExportContent::Motion;
    if (!preset->hasMotion() && !preset->bugs) {
        err << "error: " << presetLabel(args)
            << ": has neither a motion nor a bug world to export (a twister is exported with "
               "warp --obj)\n";
        return kExitUsage;
    }
    if (motion && !preset->hasMotion()) {
        err << "error: " << presetLabel(args)
            << ": has no motion section (it holds a bug world: try --content bugs)\n";
        return kExitUsage;
    }
    if (!motion && !preset->bugs) {
        err << "error: " << presetLabel(args)
            << ": has no bugs section (it holds a motion: leave out --content bugs)\n";
        return kExitUsage;
    }
    if (motion && settings.steps)
        throw UsageError(
            "--steps is used only for a bug world (--content bugs); this export is "
            "of the preset's motion: use --duration");
    bool gltf = false;
    for (const Target& target : files)
        gltf = gltf || target.format != ExportFormat::Csv;
    for (const char* flag : {"no-keyposes", "no-obstacles"}) {
        if (hasOption(args, flag) && (!motion || !gltf))
            err << "warning: --" << flag << " is used only by the glTF export of a motion; "
                << "ignored\n";
    }

    std::optional<SceneMeshes> meshes;
    if (motion) {
        applyOverrides(overrides, preset->motion, err);
        if (!withinLimits(args, preset->motion, err)) return kExitUsage;
        // The object and obstacles are meshes of the glTF only; a CSV needs the motion alone.
        if (gltf) {
            meshes = loadMeshes(args, *preset, err);
            if (!meshes) return kExitUsage;
        }
    } else if (overrides.any()) {
        err << "warning: --scheme, --levels and --s are used only by a motion; a bug world "
               "ignores them\n";
    }
    for (const Target& target : files) {
        if (const std::optional<std::string> error = missingFolder(target.file)) {
            err << "error: " << *error << '\n';
            return kExitFailure;
        }
    }

    // Each file is baked and written in turn; the lines are printed once all are written.
    std::string text;
    std::set<std::string> warned;  // a warning of both files is printed once
    std::vector<std::string> written;
    for (const Target& target : files) {
        ExportResult result;
        {
            ProgressBar bar(err, "export");
            result =
                exportToFile(*preset, meshes ? &*meshes : nullptr, target.file, settings,
                             presetLabel(args), [&bar](double fraction) { return bar(fraction); });
        }
        for (const std::string& warning : result.warnings)
            if (warned.insert(warning).second) err << "warning: " << warning << '\n';
        if (!result.ok()) {
            // Settings over the limits of one export are the caller's to lower: exit 2, like
            // withinLimits; any other failure (the file cannot be written) is exit 1.
            const std::optional<std::string> limit = settingsError(result.error);
            if (limit) {
                err << "error: " << presetLabel(args) << ": " << *limit << '\n';
            } else {
                err << "error: " << (result.cancelled ? "the export was cancelled" : result.error)
                    << '\n';
            }
            for (const std::string& file : written)
                err << "note: " << file << " was written\n";
            return limit ? kExitUsage : kExitFailure;
        }
        written.push_back(target.file);
        appendFileLine(text, target, settings.content, result);
    }
    return write(out, err, text) ? kExitOk : kExitFailure;
}

constexpr std::string_view kDetails =
    "Bakes the preset's motion (the one eval samples: its scheme, or --scheme, applied to its\n"
    "key poses) or its bug world (stepped as simulate steps it), and writes it as glTF 2.0\n"
    "(--gltf: .gltf, one JSON file with its buffer embedded as a base64 data URI, or .glb, one\n"
    "binary file) and/or as CSV (--csv). Files are replaced atomically: a failed export leaves\n"
    "any previous file as it was. The content is the preset's motion when it has one, else its\n"
    "bug world (--content chooses). docs/export.md has the details.\n\n"
    "Axes: glTF's, right-handed, +Y up, metres: the editor's world as it is (x, y, z). The bug\n"
    "world (z up, floor z = 0) maps as the playground draws it: bug (x, y, z) -> glTF\n"
    "(x, z, -y), so a heading a about bug +z is a turn by a about glTF +Y.\n\n"
    "Motion: the moving object (motion.object, the dart when unset) is a mesh node with\n"
    "translation and rotation channels (LINEAR, quaternions [x, y, z, w] on one hemisphere)\n"
    "sampled at t_k = k / fps from 0 to the end time, plus the end time itself; u = t / duration\n"
    "(--duration, default 4 s, the editor's), or the key poses' times when they have them (a\n"
    "given --duration is then ignored, with a warning). The key poses are axis-triad nodes\n"
    "(--no-keyposes drops them), the obstacles (scene.obstacles) static mesh nodes\n"
    "(--no-obstacles drops them). OBJ files are read relative to the preset's folder (the\n"
    "working folder for -). CSV: u,time,px,py,pz,qx,qy,qz,qw, one row per sample, the\n"
    "editor's axes.\n\n"
    "Bugs: one node per bug (its body, the head a child) and per foot, the trees and the ring\n"
    "static; the world stepped as simulate steps it, step s at time s / 60 s; --steps N\n"
    "(default 600) or --duration SECONDS (steps = round(SECONDS x 60)); a state every\n"
    "round(60 / fps) steps and the last. CSV: one row per recorded state and bug,\n"
    "step,time,id,x,y,heading,vx,vy,omega,out, then foot<k>_x,_y,_z,_down for each foot: the\n"
    "bug world's axes (z up), simulate's numbers.\n\n"
    "output: one line per file written,\n"
    "  "
    "{\"file\":F,\"format\":\"gltf\"|\"glb\"|\"csv\",\"content\":\"motion\"|\"bugs\",\"frames\":N,"
    "\n"
    "   \"nodes\":M,\"bytes\":B}\n"
    "frames: the baked samples (motion) or recorded states (bugs); nodes: the glTF nodes (not\n"
    "for CSV); bytes: the file's size. The lines are printed once every file is written;\n"
    "warnings go to standard error. Exit 2 for a bad option or preset, or an export over the\n"
    "limits of one (5,000,000 samples of a motion; 50,000,000 values of a bug world: the\n"
    "message says which option lowers it); 1 when a file cannot be written (its folder must\n"
    "exist). A progress bar is drawn on standard error when it is a terminal and the export\n"
    "runs longer than a second.\n";

}  // namespace

Command exportCommand() {
    return {
        .name = "export",
        .summary = "bake the motion or bug world into a glTF 2.0 animation (.gltf, .glb) or CSV",
        .options = withSubdivisionOptions({
            {"gltf", "FILE", "write glTF 2.0 to FILE: .gltf (buffer embedded as base64) or .glb"},
            {"csv", "FILE", "write the sampled poses (motion) or bug states (bugs) to FILE.csv"},
            {"fps", "F", "samples (motion) or states (bugs) per second, 1 to 1000 (default 60)"},
            {"duration", "SECONDS",
             "motion: the seconds from u = 0 to 1 without key times (default 4); bugs: the "
             "seconds simulated"},
            {"steps", "N", "bugs: the steps simulated (default 600, 10 s at 60 steps a second)"},
            {"content", "NAME",
             "motion or bugs (default: the motion when the preset has one, else the bug world)"},
            {"no-keyposes", "", "motion glTF: leave out the key poses' axis-triad nodes"},
            {"no-obstacles", "", "motion glTF: leave out the obstacles"},
        }),
        .handler = runExport,
        .details = kDetails,
    };
}

}  // namespace motionlab::cli
