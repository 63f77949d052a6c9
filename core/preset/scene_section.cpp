// The "scene" section of a preset and the shapes of "motion.object" and of the obstacles
// (docs/presets.md, "Objects and obstacles").
#include "preset/scene_section.h"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "preset/motion_section.h"
#include "text/format.h"

namespace motionlab::preset_sections {

using preset_json::Json;
using preset_json::JsonObject;
using preset_json::JsonValue;
using text::quoteForMessage;

namespace {

// The fields that belong to some shape, and whether each belongs to the given kind.
bool belongsTo(std::string_view field, ShapeKind kind) {
    switch (kind) {
        case ShapeKind::Dart:
        case ShapeKind::Mesh:
            return field == "scale";
        case ShapeKind::Box:
            return field == "size";
        case ShapeKind::Sphere:
            return field == "radius" || field == "subdivision";
    }
    return false;
}
constexpr std::array<const char*, 4> kShapeFields{"size", "radius", "subdivision", "scale"};

std::string shapeLabel(ShapeKind kind) {
    if (kind == ShapeKind::Mesh) return "a mesh";
    const std::string_view name = shapeKindName(kind);
    return std::string(kind == ShapeKind::Dart ? "the " : "a ") + std::string(name);
}

double parseLength(const JsonValue& value) {
    return value.numberInRange(kMinShapeLength, kMaxShapeLength);
}

ObstacleSpec parseObstacle(const JsonValue& value) {
    JsonObject object = value.object();
    ObstacleSpec obstacle;
    obstacle.shape = parseShapeFields(object, value);
    if (const auto position = object.optional("position")) {
        const std::array<double, 3> p = position->finiteNumbers<3>("[x, y, z]");
        obstacle.position = Vec3(p[0], p[1], p[2]);
    }
    if (const auto rotation = object.optional("rotation"))
        obstacle.rotation = parseRotation(*rotation);
    object.warnUnknownFields();
    return obstacle;
}

}  // namespace

ShapeSpec parseShapeFields(JsonObject& object, const JsonValue& value) {
    ShapeSpec shape;
    const std::optional<JsonValue> shapeName = object.optional("shape");
    const std::optional<JsonValue> mesh = object.optional("mesh");
    if (shapeName && mesh)
        value.fail(
            "has both \"shape\" and \"mesh\"; expected exactly one: a built-in shape or an "
            "OBJ file");
    if (mesh) {
        shape.kind = ShapeKind::Mesh;
        shape.mesh = mesh->string();
    } else {
        if (!shapeName)  // fails: "missing field"
            object.required("shape",
                            "\"dart\", \"box\" or \"sphere\" (or a field \"mesh\" "
                            "naming an OBJ file)");
        const JsonValue& name = *shapeName;
        const std::string text = name.string();
        const std::optional<ShapeKind> kind = shapeKindFromName(text);
        if (!kind)
            name.fail("expected \"dart\", \"box\" or \"sphere\", found " + quoteForMessage(text) +
                      " (an OBJ file is named by a field \"mesh\")");
        shape.kind = *kind;
    }
    switch (shape.kind) {
        case ShapeKind::Box: {
            const JsonValue size = object.required("size", "an array of 3 numbers [sx, sy, sz]");
            size.finiteNumbers<3>("[sx, sy, sz]");  // the shape and the types, with their messages
            const std::vector<JsonValue> c = size.elements();
            shape.size = Vec3(parseLength(c[0]), parseLength(c[1]), parseLength(c[2]));
            break;
        }
        case ShapeKind::Sphere:
            shape.radius = parseLength(object.required("radius", "a number"));
            if (const auto subdivision = object.optional("subdivision"))
                shape.subdivision =
                    static_cast<int>(subdivision->integerInRange(0, kMaxSphereSubdivision));
            break;
        case ShapeKind::Dart:
        case ShapeKind::Mesh:
            if (const auto scale = object.optional("scale")) shape.scale = parseLength(*scale);
            break;
    }
    for (const char* field : kShapeFields) {
        if (belongsTo(field, shape.kind)) continue;
        if (const auto other = object.optional(field))
            other->warn("not a field of " + shapeLabel(shape.kind) + "; ignored");
    }
    if (const std::optional<FieldError> error = validate(shape))
        value.failAt(error->field, error->message);
    return shape;
}

ShapeSpec parseObjectShape(const JsonValue& value) {
    JsonObject object = value.object();
    ShapeSpec shape = parseShapeFields(object, value);
    object.warnUnknownFields();
    return shape;
}

Json writeShape(const ShapeSpec& shape) {
    Json json = Json::object();
    switch (shape.kind) {
        case ShapeKind::Box:
            json["shape"] = "box";
            json["size"] = Json::array({shape.size.x, shape.size.y, shape.size.z});
            break;
        case ShapeKind::Sphere:
            json["shape"] = "sphere";
            json["radius"] = shape.radius;
            if (shape.subdivision) json["subdivision"] = *shape.subdivision;
            break;
        case ShapeKind::Dart:
            json["shape"] = "dart";
            if (shape.scale) json["scale"] = *shape.scale;
            break;
        case ShapeKind::Mesh:
            json["mesh"] = shape.mesh;
            if (shape.scale) json["scale"] = *shape.scale;
            break;
    }
    return json;
}

void parseScene(const JsonValue& value, Preset& preset) {
    JsonObject object = value.object();
    SceneSpec scene;
    if (const auto obstacles = object.optional("obstacles")) {
        const std::vector<JsonValue> elements = obstacles->elements();
        if (elements.size() > static_cast<std::size_t>(kMaxObstacles))
            obstacles->fail("expected at most " + std::to_string(kMaxObstacles) +
                            " obstacles, found " + std::to_string(elements.size()));
        scene.obstacles.reserve(elements.size());
        for (const JsonValue& element : elements)
            scene.obstacles.push_back(parseObstacle(element));
    }
    object.warnUnknownFields();
    // Every field has its type and range; validate() states the same rules for the editor.
    if (const std::optional<FieldError> error = validate(scene))
        value.failAt(error->field, error->message);
    preset.scene = std::move(scene);
}

Json writeScene(const Preset& preset) {
    Json obstacles = Json::array();
    for (const ObstacleSpec& obstacle : preset.scene->obstacles) {
        Json json = writeShape(obstacle.shape);
        const Vec3& p = obstacle.position;
        const Quat& q = obstacle.rotation;
        json["position"] = Json::array({p.x, p.y, p.z});
        json["rotation"] = Json::array({q.x, q.y, q.z, q.w});
        obstacles.push_back(std::move(json));
    }
    Json json = Json::object();
    json["obstacles"] = std::move(obstacles);
    return json;
}

}  // namespace motionlab::preset_sections
