// The "motion" section of a preset: a MotionSpec (docs/presets.md, "The motion section").
// Private to core/preset: preset.cpp lists these two functions in its table of sections.
#pragma once

#include "preset/json_reader.h"
#include "preset/preset.h"

namespace motionlab::preset_sections {

// Reads the section into preset.motion: every field's type and range, unknown fields as
// warnings, a rotation that is not unit normalised with a warning, then validate(MotionSpec)
// for the rules of the whole spec (at least two key poses).
void parseMotion(const preset_json::JsonValue& value, Preset& preset);
// The section as JSON, in the documented order; "object" last, when preset.object is set.
preset_json::Json writeMotion(const Preset& preset);

// A rotation [x, y, z, w] as key poses read it: finite, not zero; one whose norm is off 1 by more
// than kUnitQuaternionTolerance is normalised with a warning (scene obstacles read theirs so).
Quat parseRotation(const preset_json::JsonValue& value);

}  // namespace motionlab::preset_sections
