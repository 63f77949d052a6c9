// Numbers and JSON paths as text: the one formatter that every writer (presets, the CLI's JSON
// and CSV) and every message (preset diagnostics, validate() errors) uses, so that a number or a
// field reads the same wherever it is printed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace motionlab::text {

// The shortest text that reads back as exactly v, at most 17 significant digits ("0.5",
// "1e+300"); "inf", "-inf" and "nan" for the values that are not finite. For messages.
std::string formatNumber(double v);
// Appends the same text to out, or null for a value that is not finite (JSON has no infinity
// and no NaN). For JSON and CSV output; allocates only when out grows.
void appendNumber(std::string& out, double v);

// JSON paths as diagnostics print them: "motion", "motion.keyposes[2].rotation". A key that
// is not an identifier is quoted: parent["my key"]. An empty parent gives the key alone.
std::string childPath(std::string_view parent, std::string_view key);
std::string elementPath(std::string_view parent, std::size_t index);
// The same, appended to path in place: a path of any depth is built in time linear in its length.
void appendChildPath(std::string& path, std::string_view key);
void appendElementPath(std::string& path, std::size_t index);
// parent and a path relative to it ("field", ".field", "[2].field"): "parent.field",
// "parent[2].field". Either may be empty.
std::string joinPath(std::string_view parent, std::string_view relative);

// s as it is, or cut to about 40 bytes at a character boundary with "..." appended: raw input
// (a token, a name) quoted in a message.
std::string cutForMessage(std::string_view s);

// s as a JSON string literal for a message: quoted, escaped, invalid UTF-8 replaced by U+FFFD,
// and cut with "..." after about 40 bytes.
std::string quoteForMessage(std::string_view s);

}  // namespace motionlab::text
