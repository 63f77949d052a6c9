// [SECTION] Diagnostics
// [SECTION] Motion section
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

#include "math/quaternion.h"
#include "motion/subdivision.h"
#include "preset/bugs_section.h"
#include "preset/json_reader.h"

namespace motionlab {

using preset_json::formatNumber;
using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using preset_json::quoteForMessage;

// [SECTION] Diagnostics

std::string PresetDiagnostic::toString() const {
    if (path.empty()) return file + ": " + message;
    return file + ": " + path + ": " + message;
}

namespace {

// [SECTION] Motion section

// A rotation whose norm is within this of 1 is kept exactly as written, so that
// load -> save -> load is bit-exact; one further off is normalised, with a warning.
constexpr double kUnitTolerance = 1e-9;

struct InterpolationName {
    Interpolation interpolation;
    const char* name;
};
constexpr std::array<InterpolationName, 2> kInterpolationNames{{
    {Interpolation::Screw, "screw"},
    {Interpolation::Decoupled, "decoupled"},
}};

// q divided by its largest |component| (returned in scale): the same direction with a
// squared norm in [1, 4], so that norms computed from it neither under- nor overflow.
// q must not be zero.
Quat scaledByLargest(const Quat& q, double& scale) {
    scale = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    return Quat(q.w / scale, q.x / scale, q.y / scale, q.z / scale);
}

double length(const Quat& q) {
    return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

// q / |q| for any finite, non-zero q, however tiny or huge its components.
Quat normalized(const Quat& q) {
    double scale = 0.0;
    const Quat s = scaledByLargest(q, scale);
    const double n = length(s);
    return Quat(s.w / n, s.x / n, s.y / n, s.z / n);
}

// |q| for any finite, non-zero q (inf if it exceeds the largest double).
double norm(const Quat& q) {
    double scale = 0.0;
    const Quat s = scaledByLargest(q, scale);
    return scale * length(s);
}

// "[x, y, z, w]". Built by appending: GCC 12 warns falsely (-Wrestrict) on "[" + string.
std::string formatQuat(const Quat& q) {
    std::string text = "[";
    for (const double c : {q.x, q.y, q.z, q.w}) {
        if (text.size() > 1) text += ", ";
        text += formatNumber(c);
    }
    text += ']';
    return text;
}

// [x, y, z, w], unit. Zero is an error; a non-unit quaternion is normalised with a warning.
Quat parseRotation(const JsonValue& value) {
    const std::array<double, 4> c = value.finiteNumbers<4>("[x, y, z, w]");
    const Quat q(c[3], c[0], c[1], c[2]);
    if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
        value.fail("must not be the zero quaternion; expected a unit quaternion [x, y, z, w]");
    if (isUnit(q, kUnitTolerance)) return q;
    const Quat unit = normalized(q);
    value.warn("not a unit quaternion (norm " + formatNumber(norm(q)) + "); normalised to " +
               formatQuat(unit));
    return unit;
}

KeyPose parseKeyPose(const JsonValue& value) {
    JsonObject object = value.object();
    KeyPose keyPose;
    const std::array<double, 3> p = object.required("position", "an array of 3 numbers [x, y, z]")
                                        .finiteNumbers<3>("[x, y, z]");
    keyPose.position = Vec3(p[0], p[1], p[2]);
    keyPose.rotation = parseRotation(object.required("rotation", "a unit quaternion [x, y, z, w]"));
    object.warnUnknownFields();
    return keyPose;
}

std::vector<KeyPose> parseKeyPoses(const JsonValue& value) {
    const std::vector<JsonValue> elements = value.elements();
    if (elements.size() < 2)
        value.fail("expected at least 2 key poses, found " + std::to_string(elements.size()));
    std::vector<KeyPose> keyPoses;
    keyPoses.reserve(elements.size());
    for (const JsonValue& element : elements)
        keyPoses.push_back(parseKeyPose(element));
    return keyPoses;
}

Interpolation parseInterpolation(const JsonValue& value) {
    const std::string name = value.string();
    for (const InterpolationName& entry : kInterpolationNames)
        if (name == entry.name) return entry.interpolation;
    value.fail("expected \"screw\" or \"decoupled\", found " + quoteForMessage(name));
}

// The name of interpolation; a value outside the enum (possible only through a cast) is
// written as the default, "screw".
const char* interpolationName(Interpolation interpolation) {
    for (const InterpolationName& entry : kInterpolationNames)
        if (interpolation == entry.interpolation) return entry.name;
    return kInterpolationNames[0].name;
}

// "polyscrew", "fourpoint", ...: every scheme name quoted, for messages.
std::string schemeList() {
    std::string list;
    for (const Scheme scheme : kSchemes) {
        if (!list.empty()) list += ", ";
        list += '"';
        list += schemeName(scheme);
        list += '"';
    }
    return list;
}

Scheme parseScheme(const JsonValue& value) {
    const std::string name = value.string();
    if (const std::optional<Scheme> scheme = schemeFromName(name)) return *scheme;
    value.fail("expected one of " + schemeList() + ", found " + quoteForMessage(name));
}

// s is read with any scheme and kept, so that switching the scheme to "jspline" later uses
// it; with another scheme it has no effect, which the warning says.
double parseTweak(const JsonValue& value, Scheme scheme) {
    const double s = value.numberInRange(kMinJSplineS, kMaxJSplineS);
    if (scheme != Scheme::JSpline) {
        value.warn("used only by the scheme \"jspline\"; \"" + std::string(schemeName(scheme)) +
                   "\" ignores it (the value is kept)");
    }
    return s;
}

void parseMotion(const JsonValue& value, Preset& preset) {
    JsonObject object = value.object();
    MotionSpec motion;
    motion.keyPoses =
        parseKeyPoses(object.required("keyposes", "an array of at least 2 key poses"));
    if (const auto closed = object.optional("closed")) motion.closed = closed->boolean();
    if (const auto interpolation = object.optional("interpolation"))
        motion.interpolation = parseInterpolation(*interpolation);
    SubdivisionSettings& subdivision = motion.subdivision;
    if (const auto scheme = object.optional("scheme")) subdivision.scheme = parseScheme(*scheme);
    if (const auto levels = object.optional("levels"))
        subdivision.levels = static_cast<int>(levels->integerInRange(0, kMaxLevels));
    if (const auto s = object.optional("s")) subdivision.s = parseTweak(*s, subdivision.scheme);
    object.warnUnknownFields();
    preset.motion = std::move(motion);
}

Json writeKeyPose(const KeyPose& keyPose) {
    const Vec3& p = keyPose.position;
    const Quat& q = keyPose.rotation;
    Json json = Json::object();
    json["position"] = Json::array({p.x, p.y, p.z});
    json["rotation"] = Json::array({q.x, q.y, q.z, q.w});
    return json;
}

Json writeMotion(const Preset& preset) {
    Json keyPoses = Json::array();
    for (const KeyPose& keyPose : preset.motion.keyPoses)
        keyPoses.push_back(writeKeyPose(keyPose));
    Json json = Json::object();
    json["keyposes"] = std::move(keyPoses);
    json["closed"] = preset.motion.closed;
    json["interpolation"] = interpolationName(preset.motion.interpolation);
    const SubdivisionSettings& subdivision = preset.motion.subdivision;
    json["scheme"] = std::string(schemeName(subdivision.scheme));
    json["levels"] = subdivision.levels;
    // s is written where it means something (the scheme is "jspline") and wherever it differs
    // from its default, so that a value kept with another scheme survives a save.
    const double defaultS = SubdivisionSettings{}.s;
    if (subdivision.scheme == Scheme::JSpline || subdivision.s != defaultS)
        json["s"] = subdivision.s;
    return json;
}

// [SECTION] Document: header and the table of sections

constexpr const char* kFormatName = "motionlab-preset";

bool hasMotion(const Preset& preset) {
    return preset.hasMotion();
}

bool hasBugs(const Preset& preset) {
    return preset.bugs.has_value();
}

// A top-level section of the document: its key, how it is read into and written from a Preset,
// and whether a Preset has it (a section it does not have is not written). To add a section,
// write its functions and add a row here; the header and the other sections do not change.
// Sections are written in the order of this table. A document needs at least one of them.
struct PresetSection {
    const char* key;
    void (*parse)(const JsonValue& value, Preset& preset);
    Json (*write)(const Preset& preset);
    bool (*present)(const Preset& preset);
};
constexpr std::array<PresetSection, 2> kSections{{
    {"motion", parseMotion, writeMotion, hasMotion},
    {"bugs", preset_bugs::parseBugs, preset_bugs::writeBugs, hasBugs},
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
            anySection = true;
        }
    }
    if (!anySection)
        document.required("motion",
                          "an object (a preset holds a \"motion\" section, a \"bugs\" section, "
                          "or both)");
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
