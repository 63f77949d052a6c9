// The "view" section of a preset: how the editor shows a motion (the traced points, ghosts,
// which helices and screw axes are drawn, the camera), as plain data with its valid ranges and
// validate(). No editor types: ui/ maps it to its view options and camera.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

// Which screw axes the viewport draws (and whose polyscrew helices, for "selected").
enum class ScrewAxesShown {
    None,
    Selected,  // the selected key pose's segment
    All,
};
inline constexpr std::array<ScrewAxesShown, 3> kScrewAxesShown{
    ScrewAxesShown::None, ScrewAxesShown::Selected, ScrewAxesShown::All};

// "none", "selected", "all", and back (nothing for an unknown name; case-sensitive).
std::string_view screwAxesShownName(ScrewAxesShown shown);
std::optional<ScrewAxesShown> screwAxesShownFromName(std::string_view name);

// Valid ranges of the view section (a view outside them fails validate()). The camera's ranges
// are those the editor's orbit camera keeps: its zoom stops at kMinCameraDistance and
// kMaxCameraDistance, its pitch at kMaxCameraPitch, just short of a quarter turn.
namespace view_limits {
inline constexpr int kMaxGhosts = 64;
inline constexpr std::size_t kMaxTracedPoints = 64;
inline constexpr double kMaxTracedCoordinate = 1000.0;  // object coordinates, before the scale
inline constexpr double kMinObjectScale = 0.001;
inline constexpr double kMaxObjectScale = 1000.0;
inline constexpr double kMaxCameraCoordinate = 1e7;  // the target, world coordinates
inline constexpr double kMinCameraDistance = 1e-3;
inline constexpr double kMaxCameraDistance = 1e6;
inline constexpr double kMaxCameraYaw = 1e6;                   // radians, either way
inline constexpr double kMaxCameraPitch = 1.5607963267948966;  // radians, either way
}  // namespace view_limits

// An orbit camera: it looks at target from distance, turned by yaw about the world +Y axis
// (0 looks along -Z) and tilted down by pitch; perspective (45 degrees) or orthographic.
struct ViewCamera {
    Vec3 target{0.0, 0.0, 0.0};
    double distance = 18.0;
    double yaw = 0.7;
    double pitch = 0.45;
    bool orthographic = false;

    bool operator==(const ViewCamera&) const = default;
};

// The view section. Every field has a default, what the editor shows when a preset has no view
// section; the optional ones, when absent, are chosen by the editor.
struct ViewSpec {
    // Points in the object's coordinates whose helices are traced. Absent: the editor's default
    // (the eight corners of the object's bounding box); empty: none.
    std::optional<std::vector<Vec3>> tracedPoints;
    int ghosts = 8;  // copies of the object along the motion, 0 to kMaxGhosts
    ScrewAxesShown screwAxes = ScrewAxesShown::Selected;
    bool rawHelices = true;      // helices of the key poses' polyscrew
    bool smoothHelices = false;  // helices of the smoothed motion
    bool grid = true;
    bool frames = true;
    bool labels = true;
    bool object = true;
    bool smoothPath = true;
    bool rawPath = false;
    // The object's display size (it scales the traced points). Absent: suited to the motion.
    std::optional<double> objectScale;
    // Absent: the editor frames the whole motion.
    std::optional<ViewCamera> camera;

    bool operator==(const ViewSpec&) const = default;
};

// The rules of a valid view: at most kMaxTracedPoints traced points, each coordinate within
// +-kMaxTracedCoordinate; ghosts from 0 to kMaxGhosts; a known screw-axes value; an object scale
// from kMinObjectScale to kMaxObjectScale; a camera target within +-kMaxCameraCoordinate, a
// distance from kMinCameraDistance to kMaxCameraDistance, a yaw within +-kMaxCameraYaw and a
// pitch within +-kMaxCameraPitch. NaN is outside every range. The first problem found, or
// nothing; its field is the path inside the preset's "view" section ("traced_points[2][0]",
// "camera.distance"). O(traced points); allocates only for an error.
std::optional<FieldError> validate(const ViewSpec& view);

}  // namespace motionlab
