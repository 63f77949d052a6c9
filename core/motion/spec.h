// Key poses as the user edits and stores them (the document form of a motion), the motion
// settings, their valid ranges and names, and validate(), which states every rule a MotionSpec
// must keep before Motion (motion/motion.h) bakes it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "math/pose.h"
#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

// How consecutive key poses are joined.
enum class Interpolation {
    Screw,      // one screw motion per pair: the polyscrew
    Decoupled,  // linear position + quaternion slerp, for comparison
};
inline constexpr std::array<Interpolation, 2> kInterpolations{Interpolation::Screw,
                                                              Interpolation::Decoupled};

// How the key poses are smoothed before they are joined (motion/subdivision.h).
enum class Scheme {
    Polyscrew,  // no subdivision: one screw per pair of key poses
    FourPoint,  // J_0, interpolating (Dyn-Levin-Gregory)
    Jarek,      // J_1/2
    BSpline,    // J_1, cubic B-spline
    JSpline,    // J_s with a user-chosen s
};

// Every scheme, in the order that lists of them (messages, help, menus) follow.
inline constexpr std::array<Scheme, 5> kSchemes{Scheme::Polyscrew, Scheme::FourPoint, Scheme::Jarek,
                                                Scheme::BSpline, Scheme::JSpline};

// Valid ranges of the settings (a spec outside them fails validate()).
inline constexpr int kMinKeyPoses = 2;
inline constexpr int kMaxLevels = 8;
inline constexpr double kMinJSplineS = -1.5;
inline constexpr double kMaxJSplineS = 4.0;
// Every coordinate of a key pose's position is within [-kMaxCoordinate, kMaxCoordinate], as
// the bug world's positions are, so that every figure derived from a valid spec (path length,
// speeds and their jumps at 8 levels, helices, the editor's framing) stays finite.
inline constexpr double kMaxCoordinate = 1e6;
// A key pose's rotation is a unit quaternion when its norm is within this of 1.
inline constexpr double kUnitQuaternionTolerance = 1e-9;
// A key pose's time, in seconds, is at most this (about 11.6 days).
inline constexpr double kMaxKeyTime = 1e6;

// The preset / UI names: "screw", "decoupled"; "polyscrew", "fourpoint", "jarek", "bspline",
// "jspline". And back: nothing for an unknown name (names are case-sensitive).
std::string_view interpolationName(Interpolation interpolation);
std::optional<Interpolation> interpolationFromName(std::string_view name);
std::string_view schemeName(Scheme scheme);
std::optional<Scheme> schemeFromName(std::string_view name);

struct SubdivisionSettings {
    Scheme scheme = Scheme::Polyscrew;
    int levels = 4;  // 0 .. kMaxLevels
    double s = 0.5;  // for Scheme::JSpline: kMinJSplineS .. kMaxJSplineS

    bool operator==(const SubdivisionSettings&) const = default;
};

// A key pose exactly as stored in a preset: a position, a unit quaternion and, optionally, the
// time at which the motion reaches it (motion/timing.h). Kept apart from the runtime Pose so that
// load -> save -> load is bit-exact (no frame <-> quaternion round trip).
struct KeyPose {
    Vec3 position{0.0, 0.0, 0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z); unit
    std::optional<double> time;         // seconds; none: evenly spaced over the duration

    KeyPose() = default;
    KeyPose(const Vec3& position, const Quat& rotation, std::optional<double> time = {})
        : position(position), rotation(rotation), time(time) {}

    Pose toPose() const { return Pose::fromPositionRotation(position, rotation); }
    static KeyPose fromPose(const Pose& pose) { return KeyPose{pose.O, pose.rotation()}; }
};

// The "motion" section of a preset: what a polyscrew is built from.
struct MotionSpec {
    std::vector<KeyPose> keyPoses;  // at least kMinKeyPoses in a valid spec
    bool closed = false;            // closed: the last key pose is joined back to the first
    Interpolation interpolation = Interpolation::Screw;
    SubdivisionSettings subdivision;
};

// The rules of a valid spec: at least kMinKeyPoses key poses, each with a position within
// +-kMaxCoordinate (NaN is outside) and a unit rotation (within kUnitQuaternionTolerance); either
// every key pose has a time or none has, and times are finite, from 0 to kMaxKeyTime and strictly
// increasing; a known interpolation and scheme; levels from 0 to kMaxLevels; s from kMinJSplineS
// to kMaxJSplineS (kept with every scheme, used by "jspline"). The first problem found, or
// nothing; its field is the path inside the preset's "motion" section ("keyposes[2].rotation",
// "levels"). O(key poses); allocates only for an error.
std::optional<FieldError> validate(const MotionSpec& spec);

// The rules of a placement, a key pose's or an obstacle's: every coordinate of position within
// +-kMaxCoordinate (NaN is outside) and a unit rotation (not zero; within
// kUnitQuaternionTolerance). The first problem, its field under path ("keyposes[2].rotation",
// "obstacles[0].position[1]"), or nothing.
std::optional<FieldError> validatePlacement(const Vec3& position, const Quat& rotation,
                                            const std::string& path);

}  // namespace motionlab
