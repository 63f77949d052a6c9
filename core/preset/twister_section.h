// The "twister" section of a preset (a TwisterSpec, geometry/twister.h; docs/presets.md,
// "Twister"). Private to core/preset: preset.cpp lists the section's two functions in its table
// of sections.
#pragma once

#include "preset/json_reader.h"
#include "preset/preset.h"

namespace motionlab::preset_sections {

// Reads the section into preset.twister: "mesh", an object of shape fields as "motion.object"
// (required); "handles", a list of at most kMaxTwisterHandles objects (optional, default none),
// each with "grab" (required) and "pose" (optional, default the grab pose: a handle placed and
// not yet moved), each an object of "position" ([x, y, z], required) and "rotation"
// ([x, y, z, w], default the identity, normalised with a warning as key poses are), and "radius"
// (required, from kMinShapeLength to kMaxShapeLength); unknown fields as warnings; then
// validate(TwisterSpec).
void parseTwister(const preset_json::JsonValue& value, Preset& preset);
// The section as JSON: the mesh's shape fields, then every handle's grab, pose and radius.
preset_json::Json writeTwister(const Preset& preset);

}  // namespace motionlab::preset_sections
