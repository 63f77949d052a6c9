// The "twister" section of a preset (docs/presets.md, "Twister").
#include "preset/twister_section.h"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "preset/motion_section.h"
#include "preset/scene_section.h"

namespace motionlab::preset_sections {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;

namespace {

struct Placement {
    Vec3 position{0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};
};

Placement parsePlacement(const JsonValue& value) {
    JsonObject object = value.object();
    Placement placement;
    const std::array<double, 3> p = object.required("position", "an array of 3 numbers [x, y, z]")
                                        .finiteNumbers<3>("[x, y, z]");
    placement.position = Vec3(p[0], p[1], p[2]);
    if (const auto rotation = object.optional("rotation"))
        placement.rotation = parseRotation(*rotation);
    object.warnUnknownFields();
    return placement;
}

TwisterHandleSpec parseHandle(const JsonValue& value) {
    JsonObject object = value.object();
    TwisterHandleSpec handle;
    const Placement grab = parsePlacement(
        object.required("grab", "an object {\"position\": [x, y, z], \"rotation\": [x, y, z, w]}"));
    handle.grabPosition = grab.position;
    handle.grabRotation = grab.rotation;
    handle.position = grab.position;
    handle.rotation = grab.rotation;
    if (const auto pose = object.optional("pose")) {
        const Placement current = parsePlacement(*pose);
        handle.position = current.position;
        handle.rotation = current.rotation;
    }
    handle.radius = object.required("radius", "a number, the radius of influence")
                        .numberInRange(kMinShapeLength, kMaxShapeLength);
    object.warnUnknownFields();
    return handle;
}

Json placementJson(const Vec3& p, const Quat& q) {
    Json json = Json::object();
    json["position"] = Json::array({p.x, p.y, p.z});
    json["rotation"] = Json::array({q.x, q.y, q.z, q.w});
    return json;
}

}  // namespace

void parseTwister(const JsonValue& value, Preset& preset) {
    JsonObject object = value.object();
    TwisterSpec twister;
    twister.mesh = parseObjectShape(
        object.required("mesh",
                        "an object: a shape {\"shape\": \"sphere\", \"radius\": r} or an OBJ file "
                        "{\"mesh\": \"name.obj\"}"));
    if (const auto handles = object.optional("handles")) {
        const std::vector<JsonValue> elements = handles->elements();
        if (elements.size() > static_cast<std::size_t>(kMaxTwisterHandles))
            handles->fail("expected at most " + std::to_string(kMaxTwisterHandles) +
                          " handles, found " + std::to_string(elements.size()));
        twister.handles.reserve(elements.size());
        for (const JsonValue& element : elements)
            twister.handles.push_back(parseHandle(element));
    }
    object.warnUnknownFields();
    // Every field has its type and range; validate() states the same rules for the editor.
    if (const std::optional<FieldError> error = validate(twister))
        value.failAt(error->field, error->message);
    preset.twister = std::move(twister);
}

Json writeTwister(const Preset& preset) {
    const TwisterSpec& twister = *preset.twister;
    Json handles = Json::array();
    for (const TwisterHandleSpec& handle : twister.handles) {
        Json json = Json::object();
        json["grab"] = placementJson(handle.grabPosition, handle.grabRotation);
        json["pose"] = placementJson(handle.position, handle.rotation);
        json["radius"] = handle.radius;
        handles.push_back(std::move(json));
    }
    Json json = Json::object();
    json["mesh"] = writeShape(twister.mesh);
    json["handles"] = std::move(handles);
    return json;
}

}  // namespace motionlab::preset_sections
