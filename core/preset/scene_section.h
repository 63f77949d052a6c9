// The "scene" section of a preset (a SceneSpec) and the shapes that it and "motion.object" hold
// (docs/presets.md, "Objects and obstacles"). Private to core/preset: preset.cpp lists the
// section's two functions in its table of sections; motion_section.cpp reads and writes the object.
#pragma once

#include "geometry/shape.h"
#include "preset/json_reader.h"
#include "preset/preset.h"

namespace motionlab::preset_sections {

// The shape fields of an object being read: exactly one of "shape" ("dart", "box", "sphere")
// or "mesh" (an OBJ file name), the fields of that shape (size; radius and subdivision; scale),
// each against its range, and a warning for each shape field that belongs to another shape (the
// value is ignored). Other fields are left to the caller, which warns about unknown ones.
ShapeSpec parseShapeFields(preset_json::JsonObject& object, const preset_json::JsonValue& value);
// "motion.object": an object of shape fields only.
ShapeSpec parseObjectShape(const preset_json::JsonValue& value);
// The shape's fields: "shape" or "mesh" first, then its own fields; optional ones when set.
preset_json::Json writeShape(const ShapeSpec& shape);

// Reads the section into preset.scene: "obstacles", a list of at most kMaxObstacles objects, each
// shape fields and an optional position ([x, y, z], default the origin) and rotation ([x, y, z, w],
// default the identity, normalised with a warning as key poses are); then validate(SceneSpec).
void parseScene(const preset_json::JsonValue& value, Preset& preset);
// The section as JSON: every obstacle's shape fields, position and rotation.
preset_json::Json writeScene(const Preset& preset);

}  // namespace motionlab::preset_sections
