// The "view" section of a preset: a ViewSpec (docs/presets.md).
#include "preset/view_section.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "text/format.h"

namespace motionlab::preset_sections {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using text::quoteForMessage;

namespace {

// [x, y, z], each coordinate from -bound to bound.
Vec3 parsePoint(const JsonValue& value, double bound) {
    value.finiteNumbers<3>("[x, y, z]");  // the shape and the types, with their messages
    const std::vector<JsonValue> c = value.elements();
    return Vec3(c[0].numberInRange(-bound, bound), c[1].numberInRange(-bound, bound),
                c[2].numberInRange(-bound, bound));
}

std::vector<Vec3> parseTracedPoints(const JsonValue& value) {
    const std::vector<JsonValue> elements = value.elements();
    if (elements.size() > view_limits::kMaxTracedPoints)
        value.fail("expected at most " + std::to_string(view_limits::kMaxTracedPoints) +
                   " traced points, found " + std::to_string(elements.size()));
    std::vector<Vec3> points;
    points.reserve(elements.size());
    for (const JsonValue& element : elements)
        points.push_back(parsePoint(element, view_limits::kMaxTracedCoordinate));
    return points;
}

ScrewAxesShown parseScrewAxes(const JsonValue& value) {
    const std::string name = value.string();
    if (const std::optional<ScrewAxesShown> shown = screwAxesShownFromName(name)) return *shown;
    value.fail("expected \"none\", \"selected\" or \"all\", found " + quoteForMessage(name));
}

ViewCamera parseCamera(const JsonValue& value) {
    using namespace view_limits;
    JsonObject object = value.object();
    ViewCamera camera;
    camera.target = parsePoint(object.required("target", "an array of 3 numbers [x, y, z]"),
                               kMaxCameraCoordinate);
    camera.distance = object.required("distance", "a number")
                          .numberInRange(kMinCameraDistance, kMaxCameraDistance);
    camera.yaw = object.required("yaw", "a number").numberInRange(-kMaxCameraYaw, kMaxCameraYaw);
    camera.pitch =
        object.required("pitch", "a number").numberInRange(-kMaxCameraPitch, kMaxCameraPitch);
    if (const auto orthographic = object.optional("orthographic"))
        camera.orthographic = orthographic->boolean();
    object.warnUnknownFields();
    return camera;
}

// The view's switches, in the order they are written.
struct Switch {
    const char* key;
    bool ViewSpec::*field;
};
constexpr std::array<Switch, 8> kSwitches{{
    {"raw_helices", &ViewSpec::rawHelices},
    {"smooth_helices", &ViewSpec::smoothHelices},
    {"grid", &ViewSpec::grid},
    {"frames", &ViewSpec::frames},
    {"labels", &ViewSpec::labels},
    {"object", &ViewSpec::object},
    {"smooth_path", &ViewSpec::smoothPath},
    {"raw_path", &ViewSpec::rawPath},
}};

}  // namespace

void parseView(const JsonValue& value, Preset& preset) {
    JsonObject object = value.object();
    ViewSpec view;
    if (const auto points = object.optional("traced_points"))
        view.tracedPoints = parseTracedPoints(*points);
    if (const auto ghosts = object.optional("ghosts"))
        view.ghosts = static_cast<int>(ghosts->integerInRange(0, view_limits::kMaxGhosts));
    if (const auto axes = object.optional("screw_axes")) view.screwAxes = parseScrewAxes(*axes);
    for (const Switch& s : kSwitches)
        if (const auto field = object.optional(s.key)) view.*s.field = field->boolean();
    if (const auto scale = object.optional("object_scale"))
        view.objectScale =
            scale->numberInRange(view_limits::kMinObjectScale, view_limits::kMaxObjectScale);
    if (const auto camera = object.optional("camera")) view.camera = parseCamera(*camera);
    object.warnUnknownFields();
    // Every field has its type and range; validate() states the same rules for the editor.
    if (const std::optional<FieldError> error = validate(view))
        value.failAt(error->field, error->message);
    preset.view = std::move(view);
}

namespace {

Json point(const Vec3& p) {
    return Json::array({p.x, p.y, p.z});
}

}  // namespace

Json writeView(const Preset& preset) {
    const ViewSpec& view = *preset.view;
    Json json = Json::object();
    if (view.tracedPoints) {
        Json points = Json::array();
        for (const Vec3& p : *view.tracedPoints)
            points.push_back(point(p));
        json["traced_points"] = std::move(points);
    }
    json["ghosts"] = view.ghosts;
    json["screw_axes"] = std::string(screwAxesShownName(view.screwAxes));
    for (const Switch& s : kSwitches)
        json[s.key] = view.*s.field;
    if (view.objectScale) json["object_scale"] = *view.objectScale;
    if (view.camera) {
        const ViewCamera& camera = *view.camera;
        Json c = Json::object();
        c["target"] = point(camera.target);
        c["distance"] = camera.distance;
        c["yaw"] = camera.yaw;
        c["pitch"] = camera.pitch;
        c["orthographic"] = camera.orthographic;
        json["camera"] = std::move(c);
    }
    return json;
}

}  // namespace motionlab::preset_sections
