// The JSON document a preset is read into and written from, and how it is written. Private to
// core/preset: it includes nlohmann-json, which the preset library does not export.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace motionlab::preset_json {

// Objects keep the order of the file, so unknown-field warnings come in file order and
// written files list their fields in the order they were added.
using Json = nlohmann::ordered_json;

// value as readable JSON: objects one field per line, indented by 2 spaces a level; arrays of
// scalars on one line ("[0.0, 0.6, 0.0, 0.8]"), other arrays one element per line. Doubles in
// the shortest form that reads back exactly; invalid UTF-8 in strings becomes U+FFFD. Ends
// without a newline.
std::string dumpReadable(const Json& value);

}  // namespace motionlab::preset_json
