// Reading preset JSON with precise diagnostics: a strict parser that reports line and column,
// and a cursor over the parsed document that knows its JSON path and checks every type.
// Private to core/preset (it includes nlohmann-json, which the library does not export). Each
// section (motion_section.cpp, bugs_section.cpp) reads its fields through JsonValue and
// JsonObject, so every section reports errors the same way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "preset/diagnostic.h"
#include "preset/json.h"
#include "text/format.h"

namespace motionlab::preset_json {

// The first error of a parse, thrown by ParseContext::fail and caught by parsePreset. It is
// internal to core/: parsePreset turns it into PresetLoadResult::error.
struct ParseFailure {
    PresetDiagnostic diagnostic;
};

// The state of one parse: the file label that every diagnostic carries, and the warnings.
class ParseContext {
  public:
    explicit ParseContext(std::string fileLabel) : file_(std::move(fileLabel)) {}

    // Records a warning. Only the first kMaxWarnings are kept; the rest are counted, and
    // takeWarnings() ends with one warning that says how many were left out.
    void warn(std::string path, std::string message);
    // True once kMaxWarnings are kept, so a caller may skip composing a warning and only
    // count it with warnOmitted().
    bool warningsFull() const { return warnings_.size() >= kMaxWarnings; }
    void warnOmitted() { ++omittedWarnings_; }
    [[noreturn]] void fail(std::string path, std::string message) const;
    std::vector<PresetDiagnostic> takeWarnings();

    static constexpr std::size_t kMaxWarnings = 100;

  private:
    std::string file_;
    std::vector<PresetDiagnostic> warnings_;
    std::size_t omittedWarnings_ = 0;
};

// Parses strict JSON (RFC 8259: no comments, no trailing text; a leading UTF-8 byte order mark
// is skipped). Fails with the line and column of a syntax error, and with the JSON path of a
// number too large for a double. A key repeated in one object is a warning; the last wins.
// Takes time about linear in the text's size, whatever its shape. Containers nested deeper than
// 64 levels are kept empty (a preset's own nest at most 7 deep), so deep nesting costs almost no
// memory; a number too large for a double below them fails at the outermost one not kept.
Json parseJson(std::string_view text, ParseContext& context);

class JsonObject;

// One value of the parsed document and its JSON path. The accessors check the type and fail
// with "expected <type>, found <what was there>"; a value is never returned unchecked.
// Refers to the document and the context, which must outlive it.
class JsonValue {
  public:
    JsonValue(const Json& json, std::string path, ParseContext& context)
        : json_(json), path_(std::move(path)), context_(context) {}

    const std::string& path() const { return path_; }
    const Json& json() const { return json_; }

    // A number (integer or not) that is finite; returned as the nearest double.
    double finiteNumber() const;
    // An integer written without fraction or exponent, within the range of int64.
    std::int64_t integer() const;
    // An integer (as integer()) from lo to hi inclusive. Anything else, of any type, fails with
    // "expected an integer from lo to hi, found ...".
    std::int64_t integerInRange(std::int64_t lo, std::int64_t hi) const;
    // A finite number from lo to hi inclusive. Anything else fails with "expected a number from
    // lo to hi, found ...".
    double numberInRange(double lo, double hi) const;
    bool boolean() const;
    std::string string() const;
    // The elements of an array of any length, each with its path.
    std::vector<JsonValue> elements() const;
    // An array of exactly N finite numbers; layout names them in messages, e.g. "[x, y, z]".
    template <std::size_t N>
    std::array<double, N> finiteNumbers(std::string_view layout) const {
        std::array<double, N> numbers{};
        readFiniteNumbers(numbers.data(), N, layout);
        return numbers;
    }
    JsonObject object() const;

    [[noreturn]] void fail(std::string message) const { context_.fail(path_, std::move(message)); }
    // Fails at a path below this value: relative is ".field", "[2].field" or "field".
    [[noreturn]] void failAt(std::string_view relative, std::string message) const {
        context_.fail(text::joinPath(path_, relative), std::move(message));
    }
    void warn(std::string message) const { context_.warn(path_, std::move(message)); }

  private:
    friend class JsonObject;  // creates the values of its fields

    void readFiniteNumbers(double* out, std::size_t count, std::string_view layout) const;
    [[noreturn]] void failType(std::string_view expected) const;

    const Json& json_;
    std::string path_;
    ParseContext& context_;
};

// A JSON object being read. Fields are taken by name; warnUnknownFields() then warns about
// every field that was never asked for, so a section cannot forget to report unknown fields
// as long as it calls warnUnknownFields() once it has read all it knows.
class JsonObject {
  public:
    // The field key; fails with "missing field; expected <expected>" when it is absent.
    JsonValue required(std::string_view key, std::string_view expected);
    // The field key, or nothing when it is absent.
    std::optional<JsonValue> optional(std::string_view key);
    void warnUnknownFields() const;

  private:
    friend class JsonValue;  // JsonValue::object() checks the type, then constructs
    explicit JsonObject(JsonValue value) : value_(std::move(value)) {}

    JsonValue value_;
    std::vector<std::string> known_;  // every key asked for, present or not
};

}  // namespace motionlab::preset_json
