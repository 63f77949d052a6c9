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

std::optional<FieldError> checkKeyPose(const KeyPose& keyPose, std::size_t index) {
    const std::string path = text::elementPath("keyposes", index);
    const Vec3& p = keyPose.position;
    for (int c = 0; c < 3; ++c)
        if (!(std::abs(p[c]) <= kMaxCoordinate))  // false for NaN
            return FieldError{text::elementPath(path + ".position", static_cast<std::size_t>(c)),
                              "expected a number from " + text::formatNumber(-kMaxCoordinate) +
                                  " to " + text::formatNumber(kMaxCoordinate) + ", found " +
                                  text::formatNumber(p[c])};
    const Quat& q = keyPose.rotation;
    if (q.w == 0.0 && q.x == 0.0 && q.y == 0.0 && q.z == 0.0)
        return FieldError{
            path + ".rotation",
            "must not be the zero quaternion; expected a unit quaternion [x, y, z, w]"};
    if (!isUnit(q, kUnitQuaternionTolerance))
        return FieldError{path + ".rotation",
                          "expected a unit quaternion [x, y, z, w], found " + quatText(q)};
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

std::optional<FieldError> validate(const MotionSpec& spec) {
    if (spec.keyPoses.size() < static_cast<std::size_t>(kMinKeyPoses))
        return FieldError{"keyposes", "expected at least " + std::to_string(kMinKeyPoses) +
                                          " key poses, found " +
                                          std::to_string(spec.keyPoses.size())};
    for (std::size_t i = 0; i < spec.keyPoses.size(); ++i)
        if (auto e = checkKeyPose(spec.keyPoses[i], i)) return e;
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
