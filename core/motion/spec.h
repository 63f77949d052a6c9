// Key poses as the user edits and stores them (the document form), and the motion settings.
#pragma once

#include <array>
#include <vector>

#include "math/pose.h"
#include "math/types.h"

namespace motionlab {

// How consecutive key poses are joined.
enum class Interpolation {
    Screw,      // one screw motion per pair: the polyscrew
    Decoupled,  // linear position + quaternion slerp, for comparison
};

// How the key poses are smoothed before they are joined (core/subdivision.h).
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

struct SubdivisionSettings {
    Scheme scheme = Scheme::Polyscrew;
    int levels = 4;  // 0 .. kMaxLevels
    double s = 0.5;  // for Scheme::JSpline: kMinJSplineS .. kMaxJSplineS

    bool operator==(const SubdivisionSettings&) const = default;
};

// A key pose exactly as stored in a preset: a position and a unit quaternion. Kept apart from
// the runtime Pose so that load -> save -> load is bit-exact (no frame <-> quaternion round trip).
struct KeyPose {
    Vec3 position{0.0, 0.0, 0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};  // (w, x, y, z); unit

    Pose toPose() const { return Pose::fromPositionRotation(position, rotation); }
    static KeyPose fromPose(const Pose& pose) { return KeyPose{pose.O, pose.rotation()}; }
};

// The "motion" section of a preset: what a polyscrew is built from.
struct MotionSpec {
    std::vector<KeyPose> keyPoses;  // at least two in a valid preset
    bool closed = false;            // closed: the last key pose is joined back to the first
    Interpolation interpolation = Interpolation::Screw;
    SubdivisionSettings subdivision;
};

}  // namespace motionlab
