#include "motion/spec.h"

#include <cmath>
#include <string>

#include "math/quaternion.h"
#include "text/enum_names.h"
#include "text/format.h"

namespace motionlab {

namespace {

using text::EnumName;
using text::known;
using text::nameOf;
using text::valueOf;

constexpr std::array<EnumName<Interpolation>, 2> kInterpolationNames{{
    {Interpolation::Screw, "screw"},
    {Interpolation::Decoupled, "decoupled"},
}};
constexpr std::array<EnumName<Scheme>, 5> kSchemeNames{{
    {Scheme::Polyscrew, "polyscrew"},
    {Scheme::FourPoint, "fourpoint"},
    {Scheme::Jarek, "jarek"},
    {Scheme::BSpline, "bspline"},
    {Scheme::JSpline, "jspline"},
}};

std::string quatText(const Quat& q) {
    std::string text = "[";
    for (const double c : {q.x, q.y, q.z, q.w}) {
        if (text.size() > 1) text += ", ";
        text += text::formatNumber(c);
    }
    text += ']';
    return text;
}

// Either every key pose has a time or none has; times are in [0, kMaxKeyTime] and strictly
// increasing.
std::optional<FieldError> checkTimes(const std::vector<KeyPose>& keyPoses) {
    const bool timed = keyPoses.front().time.has_value();
    for (std::size_t i = 0; i < keyPoses.size(); ++i) {
        const std::optional<double>& time = keyPoses[i].time;
        const std::string path = text::elementPath("keyposes", i) + ".time";
        if (time.has_value() != timed)
            return FieldError{path, std::string(timed ? "missing" : "unexpected") +
                                        ": either every key pose has a time or none has "
                                        "(keyposes[0] has " +
                                        (timed ? "one)" : "none)")};
        if (!timed) continue;
        if (!(*time >= 0.0 && *time <= kMaxKeyTime))
            return FieldError{path, "expected a time in seconds from 0 to " +
                                        text::formatNumber(kMaxKeyTime) + ", found " +
                                        text::formatNumber(*time)};
        if (i > 0 && !(*time > *keyPoses[i - 1].time))
            return FieldError{
                path, "expected a time greater than keyposes[" + std::to_string(i - 1) +
                          "].time (" + text::formatNumber(*keyPoses[i - 1].time) + "), found " +
                          text::formatNumber(*time) + "; times must strictly increase"};
    }
    return std::nullopt;
}

}  // namespace

// A value outside the enum (possible only through a cast) is named as the default.
std::string_view interpolationName(Interpolation interpolation) {
    return nameOf(kInterpolationNames, interpolation, kInterpolationNames[0].name);
}
std::optional<Interpolation> interpolationFromName(std::string_view name) {
    return valueOf(kInterpolationNames, name);
}
std::string_view schemeName(Scheme scheme) {
    return nameOf(kSchemeNames, scheme, kSchemeNames[0].name);
}
std::optional<Scheme> schemeFromName(std::string_view name) {
    return valueOf(kSchemeNames, name);
}

std::optional<FieldError> validatePlacement(const Vec3& position, const Quat& rotation,
                                            const std::string& path) {
    for (int c = 0; c < 3; ++c)
        if (!(std::abs(position[c]) <= kMaxCoordinate))  // false for NaN
            return FieldError{text::elementPath(path + ".position", static_cast<std::size_t>(c)),
                              "expected a number from " + text::formatNumber(-kMaxCoordinate) +
                                  " to " + text::formatNumber(kMaxCoordinate) + ", found " +
                                  text::formatNumber(position[c])};
    const Quat& q = rotation;
    if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
        return FieldError{
            path + ".rotation",
            "must not be the zero quaternion; expected a unit quaternion [x, y, z, w]"};
    if (!isUnit(q, kUnitQuaternionTolerance))
        return FieldError{path + ".rotation",
                          "expected a unit quaternion [x, y, z, w], found " + quatText(q)};
    return std::nullopt;
}

std::optional<FieldError> validate(const MotionSpec& spec) {
    if (spec.keyPoses.size() < static_cast<std::size_t>(kMinKeyPoses))
        return FieldError{"keyposes", "expected at least " + std::to_string(kMinKeyPoses) +
                                          " key poses, found " +
                                          std::to_string(spec.keyPoses.size())};
    for (std::size_t i = 0; i < spec.keyPoses.size(); ++i)
        if (auto e = validatePlacement(spec.keyPoses[i].position, spec.keyPoses[i].rotation,
                                       text::elementPath("keyposes", i)))
            return e;
    if (auto e = checkTimes(spec.keyPoses)) return e;
    if (!known(kInterpolationNames, spec.interpolation))
        return FieldError{"interpolation",
                          "unknown interpolation (value " +
                              std::to_string(static_cast<int>(spec.interpolation)) +
                              "); expected \"screw\" or \"decoupled\""};
    const SubdivisionSettings& subdivision = spec.subdivision;
    if (!known(kSchemeNames, subdivision.scheme))
        return FieldError{"scheme", "unknown scheme (value " +
                                        std::to_string(static_cast<int>(subdivision.scheme)) + ")"};
    if (subdivision.levels < 0 || subdivision.levels > kMaxLevels)
        return FieldError{"levels", "expected an integer from 0 to " + std::to_string(kMaxLevels) +
                                        ", found " + std::to_string(subdivision.levels)};
    if (!(subdivision.s >= kMinJSplineS && subdivision.s <= kMaxJSplineS))
        return FieldError{"s", "expected a number from " + text::formatNumber(kMinJSplineS) +
                                   " to " + text::formatNumber(kMaxJSplineS) + ", found " +
                                   text::formatNumber(subdivision.s)};
    return std::nullopt;
}

}  // namespace motionlab
