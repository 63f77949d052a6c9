// The "view" section of a preset: a ViewSpec (docs/presets.md, "The view section"). Private to
// core/preset: preset.cpp lists these two functions in its table of sections.
#pragma once

#include "preset/json_reader.h"
#include "preset/preset.h"

namespace motionlab::preset_sections {

// Reads the section into preset.view: every field optional, each against its range
// (view_limits), unknown fields as warnings, then validate(ViewSpec).
void parseView(const preset_json::JsonValue& value, Preset& preset);
// The section as JSON: every field with a default, in the documented order, and the optional
// ones (traced_points, object_scale, camera) when they are set.
preset_json::Json writeView(const Preset& preset);

}  // namespace motionlab::preset_sections
