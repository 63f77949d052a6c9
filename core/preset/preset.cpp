// [SECTION] Document: header and the table of sections
// [SECTION] parsePreset, serializePreset
#include "preset/preset.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <new>
#include <optional>
#include <string>
#include <utility>

#include "preset/bugs_section.h"
#include "preset/json_reader.h"
#include "preset/motion_section.h"
#include "preset/scene_section.h"
#include "preset/twister_section.h"
#include "preset/view_section.h"
#include "text/format.h"

namespace motionlab {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using text::quoteForMessage;

namespace {

// [SECTION] Document: header and the table of sections

constexpr const char* kFormatName = "motionlab-preset";

bool hasMotion(const Preset& preset) {
    return preset.hasMotion();
}

bool hasBugs(const Preset& preset) {
    return preset.bugs.has_value();
}

bool hasView(const Preset& preset) {
    return preset.view.has_value();
}

bool hasScene(const Preset& preset) {
    return preset.scene.has_value();
}

bool hasTwister(const Preset& preset) {
    return preset.twister.has_value();
}

// A top-level section of the document: its key, how it is read into and written from a Preset,
// and whether a Preset has it (a section it does not have is not written). To add a section,
// write its functions and add a row here; the header and the other sections do not change.
// Sections are written in the order of this table. A document needs at least one section of
// content; the view only says how the content is shown, and the scene's obstacles are what a
// motion moves among.
struct PresetSection {
    const char* key;
    void (*parse)(const JsonValue& value, Preset& preset);
    Json (*write)(const Preset& preset);
    bool (*present)(const Preset& preset);
    bool content = true;
};
constexpr std::array<PresetSection, 5> kSections{{
    {"motion", preset_sections::parseMotion, preset_sections::writeMotion, hasMotion},
    {"bugs", preset_sections::parseBugs, preset_sections::writeBugs, hasBugs},
    {"scene", preset_sections::parseScene, preset_sections::writeScene, hasScene, false},
    {"twister", preset_sections::parseTwister, preset_sections::writeTwister, hasTwister},
    {"view", preset_sections::parseView, preset_sections::writeView, hasView, false},
}};

void checkFormat(const JsonValue& value) {
    const std::string expected = std::string("\"") + kFormatName + "\"";
    const std::string format = value.string();
    if (format != kFormatName)
        value.fail("expected " + expected + ", found " + quoteForMessage(format) +
                   "; this is not a motionlab preset");
}

// Versions are whole numbers. A reader accepts every version from 1 to kPresetVersion; a
// newer file may mean something this build cannot know, so it is refused, not guessed at.
void checkVersion(const JsonValue& value) {
    const std::int64_t version = value.integer();
    if (version < 1)
        value.fail("expected a format version of 1 or more, found " + std::to_string(version));
    if (version > kPresetVersion)
        value.fail("the file has format version " + std::to_string(version) +
                   ", so it was written by a newer motionlab; this one reads versions up to " +
                   std::to_string(kPresetVersion));
}

Preset parseDocument(const JsonValue& root) {
    JsonObject document = root.object();
    checkFormat(document.required("format", "the string \"motionlab-preset\""));
    checkVersion(document.required("version", "the format version, an integer"));
    Preset preset;
    if (const auto name = document.optional("name")) preset.name = name->string();
    bool anySection = false;
    for (const PresetSection& section : kSections) {
        if (const auto value = document.optional(section.key)) {
            section.parse(*value, preset);
            anySection = anySection || section.content;
        }
    }
    if (!anySection)
        document.required("motion",
                          "an object (a preset holds a \"motion\" section, a \"bugs\" section, "
                          "a \"twister\" section, or several)");
    document.warnUnknownFields();
    return preset;
}

bool isBlank(std::string_view text) {
    return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

// A failed result that can be built even when memory is exhausted: if the message cannot be
// allocated, the error is left with empty fields rather than thrown.
PresetLoadResult failedResult(const std::string& file, const char* message) noexcept {
    PresetLoadResult result;
    try {
        result.error = PresetDiagnostic{file, "", message};
    } catch (...) {
        result.error.emplace();
    }
    return result;
}

}  // namespace

// [SECTION] parsePreset, serializePreset

PresetLoadResult parsePreset(std::string_view text, const std::string& fileLabel) {
    try {
        PresetLoadResult result;
        preset_json::ParseContext context(fileLabel);
        try {
            if (isBlank(text))
                context.fail("", "the file is empty; expected a motionlab preset (a JSON object)");
            const Json document = preset_json::parseJson(text, context);
            result.preset = parseDocument(JsonValue(document, "", context));
        } catch (const preset_json::ParseFailure& parseFailure) {
            result.error = parseFailure.diagnostic;
        }
        result.warnings = context.takeWarnings();
        return result;
    } catch (const std::bad_alloc&) {
        return failedResult(fileLabel, "out of memory while reading the preset");
    } catch (...) {
        return failedResult(fileLabel, "internal error while reading the preset");
    }
}

std::optional<PresetDiagnostic> validate(const Preset& preset, const std::string& fileLabel) {
    const auto diagnostic = [&](std::string_view section, const FieldError& error) {
        return PresetDiagnostic{fileLabel, text::joinPath(section, error.field), error.message};
    };
    if (!preset.hasMotion() && !preset.bugs && !preset.twister)
        return PresetDiagnostic{fileLabel, "motion",
                                "a preset holds a \"motion\" section, a \"bugs\" section, a "
                                "\"twister\" section, or several"};
    if (preset.hasMotion()) {
        if (const std::optional<FieldError> error = validate(preset.motion))
            return diagnostic("motion", *error);
    }
    if (preset.object) {
        if (const std::optional<FieldError> error = validate(*preset.object))
            return diagnostic("motion.object", *error);
    }
    if (preset.bugs) {
        if (const std::optional<FieldError> error = validate(*preset.bugs))
            return diagnostic("bugs", *error);
    }
    if (preset.scene) {
        if (const std::optional<FieldError> error = validate(*preset.scene))
            return diagnostic("scene", *error);
    }
    if (preset.twister) {
        if (const std::optional<FieldError> error = validate(*preset.twister))
            return diagnostic("twister", *error);
    }
    if (preset.view) {
        if (const std::optional<FieldError> error = validate(*preset.view))
            return diagnostic("view", *error);
    }
    return std::nullopt;
}

std::string serializePreset(const Preset& preset) {
    Json document = Json::object();
    document["format"] = kFormatName;
    document["version"] = kPresetVersion;
    document["name"] = preset.name;
    for (const PresetSection& section : kSections)
        if (section.present(preset)) document[section.key] = section.write(preset);
    // replace: a name that is not valid UTF-8 is written with U+FFFD instead of throwing.
    return preset_json::dumpReadable(document) + "\n";
}

}  // namespace motionlab
