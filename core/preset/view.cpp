#include "preset/view.h"

#include <string>

#include "text/enum_names.h"
#include "text/format.h"

namespace motionlab {

namespace {

using text::EnumName;

constexpr std::array<EnumName<ScrewAxesShown>, 3> kScrewAxesNames{{
    {ScrewAxesShown::None, "none"},
    {ScrewAxesShown::Selected, "selected"},
    {ScrewAxesShown::All, "all"},
}};

// "expected a number from lo to hi, found v", as the preset reader says it. The field's path is
// built only for an error.
template <class Path>
std::optional<FieldError> checkNumber(const Path& path, double v, double lo, double hi) {
    if (v >= lo && v <= hi) return std::nullopt;  // false for NaN
    return FieldError{path(), "expected a number from " + text::formatNumber(lo) + " to " +
                                  text::formatNumber(hi) + ", found " + text::formatNumber(v)};
}

std::optional<FieldError> checkField(const char* field, double v, double lo, double hi) {
    return checkNumber([field] { return std::string(field); }, v, lo, hi);
}

// Each coordinate of p within [-bound, bound]; field names the point ("camera.target").
template <class Path>
std::optional<FieldError> checkPoint(const Path& field, const Vec3& p, double bound) {
    for (int c = 0; c < 3; ++c) {
        const auto path = [&] { return text::elementPath(field(), static_cast<std::size_t>(c)); };
        if (auto e = checkNumber(path, p[c], -bound, bound)) return e;
    }
    return std::nullopt;
}

}  // namespace

std::string_view screwAxesShownName(ScrewAxesShown shown) {
    return text::nameOf(kScrewAxesNames, shown, kScrewAxesNames[1].name);
}

std::optional<ScrewAxesShown> screwAxesShownFromName(std::string_view name) {
    return text::valueOf(kScrewAxesNames, name);
}

std::optional<FieldError> validate(const ViewSpec& view) {
    using namespace view_limits;
    if (view.tracedPoints) {
        const std::vector<Vec3>& points = *view.tracedPoints;
        if (points.size() > kMaxTracedPoints)
            return FieldError{"traced_points",
                              "expected at most " + std::to_string(kMaxTracedPoints) +
                                  " traced points, found " + std::to_string(points.size())};
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto field = [i] { return text::elementPath("traced_points", i); };
            if (auto e = checkPoint(field, points[i], kMaxTracedCoordinate)) return e;
        }
    }
    if (view.ghosts < 0 || view.ghosts > kMaxGhosts)
        return FieldError{"ghosts", "expected an integer from 0 to " + std::to_string(kMaxGhosts) +
                                        ", found " + std::to_string(view.ghosts)};
    if (!text::known(kScrewAxesNames, view.screwAxes))
        return FieldError{"screw_axes", "unknown screw axes (value " +
                                            std::to_string(static_cast<int>(view.screwAxes)) +
                                            "); expected \"none\", \"selected\" or \"all\""};
    if (view.objectScale) {
        if (auto e =
                checkField("object_scale", *view.objectScale, kMinObjectScale, kMaxObjectScale))
            return e;
    }
    if (view.camera) {
        const ViewCamera& camera = *view.camera;
        if (auto e = checkPoint([] { return std::string("camera.target"); }, camera.target,
                                kMaxCameraCoordinate))
            return e;
        if (auto e = checkField("camera.distance", camera.distance, kMinCameraDistance,
                                kMaxCameraDistance))
            return e;
        if (auto e = checkField("camera.yaw", camera.yaw, -kMaxCameraYaw, kMaxCameraYaw)) return e;
        if (auto e = checkField("camera.pitch", camera.pitch, -kMaxCameraPitch, kMaxCameraPitch))
            return e;
    }
    return std::nullopt;
}

}  // namespace motionlab
