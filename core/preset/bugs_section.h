// The "bugs" section of a preset: a BugWorldSpec (docs/presets.md, "The bugs section"). Private
// to core/preset: preset.cpp lists these two functions in its table of sections.
#pragma once

#include "preset/json_reader.h"
#include "preset/preset.h"

namespace motionlab::preset_sections {

// Reads the section into preset.bugs: every field against its range (bug_limits), unknown
// fields as warnings, then validate() for the rules that join fields (a bug's mass against dt
// and the attraction gain, a target together with waypoints or a path, a recording's bug).
void parseBugs(const preset_json::JsonValue& value, Preset& preset);
// The section as JSON, every field written, in the documented order; the fields added after
// the first release (steering, path, recording) only when they are not the default, so that a
// world that does not use them is written as before they existed.
preset_json::Json writeBugs(const Preset& preset);

}  // namespace motionlab::preset_sections
