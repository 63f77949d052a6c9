// The "motion" section of a preset: a MotionSpec (docs/presets.md).
#include "preset/motion_section.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "math/quaternion.h"
#include "motion/spec.h"
#include "preset/scene_section.h"
#include "text/format.h"

namespace motionlab::preset_sections {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using text::formatNumber;
using text::quoteForMessage;

namespace {

// A rotation whose norm is within this of 1 is kept exactly as written, so that
// load -> save -> load is bit-exact; one further off is normalised, with a warning.
constexpr double kUnitTolerance = kUnitQuaternionTolerance;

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

// |q| as text for any finite, non-zero q, also where it exceeds the largest double (every
// component 1.7e308 gives "3.4e+308"): the power of ten is taken from the largest component.
std::string formatNorm(const Quat& q) {
    double scale = 0.0;
    const Quat s = scaledByLargest(q, scale);
    const double n = scale * length(s);
    if (std::isfinite(n)) return formatNumber(n);
    // n = m x 10^e with m = scale / 10^e x |s|; 10^e for the exponent of scale is finite.
    int e = static_cast<int>(std::floor(std::log10(scale)));
    double m = scale / std::pow(10.0, e) * length(s);
    if (m >= 10.0) {
        m /= 10.0;
        ++e;
    }
    char digits[32];
    const auto result =
        std::to_chars(digits, digits + sizeof digits, m, std::chars_format::general, 15);
    return std::string(digits, result.ptr) + "e+" + std::to_string(e);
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

}  // namespace

// [x, y, z, w], unit. Zero is an error; a non-unit quaternion is normalised with a warning.
Quat parseRotation(const JsonValue& value) {
    const std::array<double, 4> c = value.finiteNumbers<4>("[x, y, z, w]");
    const Quat q(c[3], c[0], c[1], c[2]);
    if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
        value.fail("must not be the zero quaternion; expected a unit quaternion [x, y, z, w]");
    if (isUnit(q, kUnitTolerance)) return q;
    const Quat unit = normalized(q);
    value.warn("not a unit quaternion (norm " + formatNorm(q) + "); normalised to " +
               formatQuat(unit));
    return unit;
}

namespace {

KeyPose parseKeyPose(const JsonValue& value) {
    JsonObject object = value.object();
    KeyPose keyPose;
    const std::array<double, 3> p = object.required("position", "an array of 3 numbers [x, y, z]")
                                        .finiteNumbers<3>("[x, y, z]");
    keyPose.position = Vec3(p[0], p[1], p[2]);
    keyPose.rotation = parseRotation(object.required("rotation", "a unit quaternion [x, y, z, w]"));
    if (const auto time = object.optional("time"))
        keyPose.time = time->numberInRange(0.0, kMaxKeyTime);
    object.warnUnknownFields();
    return keyPose;
}

std::vector<KeyPose> parseKeyPoses(const JsonValue& value) {
    const std::vector<JsonValue> elements = value.elements();
    std::vector<KeyPose> keyPoses;
    keyPoses.reserve(elements.size());
    for (const JsonValue& element : elements)
        keyPoses.push_back(parseKeyPose(element));
    return keyPoses;
}

Interpolation parseInterpolation(const JsonValue& value) {
    const std::string name = value.string();
    if (const std::optional<Interpolation> interpolation = interpolationFromName(name))
        return *interpolation;
    value.fail("expected \"screw\" or \"decoupled\", found " + quoteForMessage(name));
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

}  // namespace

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
    if (const auto shape = object.optional("object")) preset.object = parseObjectShape(*shape);
    object.warnUnknownFields();
    // Every field has its type and range; validate() states the rules of the whole spec.
    if (const std::optional<FieldError> error = validate(motion))
        value.failAt(error->field, error->message);
    preset.motion = std::move(motion);
}

namespace {

Json writeKeyPose(const KeyPose& keyPose) {
    const Vec3& p = keyPose.position;
    const Quat& q = keyPose.rotation;
    Json json = Json::object();
    json["position"] = Json::array({p.x, p.y, p.z});
    json["rotation"] = Json::array({q.x, q.y, q.z, q.w});
    if (keyPose.time) json["time"] = *keyPose.time;
    return json;
}

}  // namespace

Json writeMotion(const Preset& preset) {
    Json keyPoses = Json::array();
    for (const KeyPose& keyPose : preset.motion.keyPoses)
        keyPoses.push_back(writeKeyPose(keyPose));
    Json json = Json::object();
    json["keyposes"] = std::move(keyPoses);
    json["closed"] = preset.motion.closed;
    json["interpolation"] = std::string(interpolationName(preset.motion.interpolation));
    const SubdivisionSettings& subdivision = preset.motion.subdivision;
    json["scheme"] = std::string(schemeName(subdivision.scheme));
    json["levels"] = subdivision.levels;
    // s is written where it means something (the scheme is "jspline") and wherever it differs
    // from its default, so that a value kept with another scheme survives a save.
    const double defaultS = SubdivisionSettings{}.s;
    if (subdivision.scheme == Scheme::JSpline || subdivision.s != defaultS)
        json["s"] = subdivision.s;
    // Written only when set, so that a preset without one saves as it did before objects.
    if (preset.object) json["object"] = writeShape(*preset.object);
    return json;
}

}  // namespace motionlab::preset_sections
