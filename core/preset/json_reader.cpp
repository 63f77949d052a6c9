#include "preset/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include "text/format.h"

namespace motionlab::preset_json {

using text::childPath;
using text::elementPath;
using text::formatNumber;
using text::quoteForMessage;

namespace {

// nlohmann's exception id for a number literal that does not fit a double, such as 1e999.
constexpr int kNumberOverflowId = 406;

bool isContinuationByte(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// What a value is, for "found ..." in messages: "null", "the number 1.5", "an object".
std::string describe(const Json& json) {
    switch (json.type()) {
        case Json::value_t::null:
            return "null";
        case Json::value_t::boolean:
            return json.get<bool>() ? "the boolean true" : "the boolean false";
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float:
            return "the number " + json.dump();
        case Json::value_t::string:
            return "the string " + quoteForMessage(json.get_ref<const std::string&>());
        case Json::value_t::array:
            if (json.empty()) return "an empty array";
            return "an array of " + std::to_string(json.size()) +
                   (json.size() == 1 ? " element" : " elements");
        case Json::value_t::object:
            return "an object";
        case Json::value_t::binary:
            return "binary data";
        case Json::value_t::discarded:
            break;
    }
    return "nothing";
}

struct TextPosition {
    std::size_t line = 1;    // 1-based
    std::size_t column = 1;  // 1-based, in characters (UTF-8 code points)
};

// The position of the character at 1-based byte offset byte (nlohmann's parse_error::byte,
// the last character read). An offset past the end is the position just after the text.
TextPosition textPosition(std::string_view text, std::size_t byte) {
    const std::size_t at = std::min(byte == 0 ? 0 : byte - 1, text.size());
    TextPosition position;
    for (std::size_t i = 0; i < at; ++i) {
        if (text[i] == '\n') {
            ++position.line;
            position.column = 1;
        } else if (!isContinuationByte(text[i])) {
            ++position.column;
        }
    }
    return position;
}

// s with every byte that does not start or continue a UTF-8 sequence (a lead byte followed by
// its continuation bytes; overlong forms are not checked) replaced by U+FFFD,
// so that a message quoting raw input (a binary file, say) is always valid text.
std::string validUtf8(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    std::size_t i = 0;
    while (i < s.size()) {
        const auto lead = static_cast<unsigned char>(s[i]);
        const std::size_t length = lead < 0x80                      ? 1
                                   : (lead >= 0xC2 && lead <= 0xDF) ? 2
                                   : (lead >= 0xE0 && lead <= 0xEF) ? 3
                                   : (lead >= 0xF0 && lead <= 0xF4) ? 4
                                                                    : 0;
        bool wellFormed = length > 0 && i + length <= s.size();
        for (std::size_t k = 1; wellFormed && k < length; ++k)
            wellFormed = isContinuationByte(s[i + k]);
        if (wellFormed) {
            out.append(s.substr(i, length));
            i += length;
        } else {
            out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
            ++i;
        }
    }
    return out;
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 2,
// column 8: " prefix, since the caller reports its own position. Unchanged if the prefix differs.
std::string syntaxReason(std::string_view what) {
    const std::size_t id = what.find("] ");
    if (id == std::string_view::npos) return validUtf8(what);
    std::string_view reason = what.substr(id + 2);
    const std::size_t colon = reason.find(": ");
    if (reason.starts_with("parse error") && colon != std::string_view::npos)
        reason.remove_prefix(colon + 2);
    return validUtf8(reason);
}

// Builds the document from nlohmann's SAX events. Unlike nlohmann's own DOM parser it knows
// the JSON path of the value being read, so a number overflow can name its field, and it
// notices a key repeated within one object. Nesting depth costs heap, not stack.
class DocumentBuilder final : public nlohmann::json_sax<Json> {
  public:
    struct Error {
        std::size_t byte = 0;  // nlohmann's 1-based offset of the last character read
        std::string token;     // the last token read
        int id = 0;            // nlohmann's exception id
        std::string what;      // nlohmann's message
        std::string path;      // JSON path of the value being read
    };

    explicit DocumentBuilder(ParseContext& context) : context_(context) {}

    Json& document() { return document_; }
    const std::optional<Error>& error() const { return error_; }

    bool null() override { return add(Json(nullptr)); }
    bool boolean(bool value) override { return add(Json(value)); }
    bool number_integer(number_integer_t value) override { return add(Json(value)); }
    bool number_unsigned(number_unsigned_t value) override { return add(Json(value)); }
    bool number_float(number_float_t value, const string_t&) override { return add(Json(value)); }
    bool string(string_t& value) override { return add(Json(std::move(value))); }
    bool binary(binary_t& value) override { return add(Json::binary(std::move(value))); }
    bool start_object(std::size_t) override { return open(Json::object()); }
    bool key(string_t& key) override;
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(Json::array()); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t byte, const std::string& token,
                     const nlohmann::json::exception& ex) override {
        error_ = Error{byte, token, ex.id, ex.what(), pathOfNextValue()};
        return false;
    }

  private:
    struct OpenContainer {
        Json* json;       // stays valid: a container is not changed while a child is open
        std::string key;  // for an object: the key of the value being read
    };

    Json& place(Json value);
    bool add(Json value) {
        place(std::move(value));
        return true;
    }
    bool open(Json container) {
        open_.push_back(OpenContainer{&place(std::move(container)), {}});
        return true;
    }
    bool close() {
        open_.pop_back();
        return true;
    }
    std::string pathOfNextValue() const;

    ParseContext& context_;
    Json document_;
    std::vector<OpenContainer> open_;
    std::optional<Error> error_;
};

Json& DocumentBuilder::place(Json value) {
    if (open_.empty()) {
        document_ = std::move(value);
        return document_;
    }
    OpenContainer& top = open_.back();
    if (top.json->is_array()) {
        top.json->push_back(std::move(value));
        return top.json->back();
    }
    Json& slot = (*top.json)[top.key];
    slot = std::move(value);
    return slot;
}

bool DocumentBuilder::key(string_t& key) {
    OpenContainer& top = open_.back();
    top.key = std::move(key);
    // The path costs O(depth) to build, so it is only built while warnings are still kept.
    if (top.json->contains(top.key) && !context_.warningsFull())
        context_.warn(pathOfNextValue(), "duplicate field; only the last one is used");
    return true;
}

// The path of the value about to be placed: every open container but the innermost holds
// its open child last; the innermost receives the next value.
std::string DocumentBuilder::pathOfNextValue() const {
    std::string path;
    for (std::size_t i = 0; i < open_.size(); ++i) {
        const OpenContainer& c = open_[i];
        if (c.json->is_object()) {
            path = childPath(path, c.key);
        } else {
            const bool innermost = i + 1 == open_.size();
            path = elementPath(path, innermost ? c.json->size() : c.json->size() - 1);
        }
    }
    return path;
}

}  // namespace

void ParseContext::warn(std::string path, std::string message) {
    if (warningsFull()) {
        ++omittedWarnings_;
        return;
    }
    warnings_.push_back(PresetDiagnostic{file_, std::move(path), std::move(message)});
}

void ParseContext::fail(std::string path, std::string message) const {
    throw ParseFailure{PresetDiagnostic{file_, std::move(path), std::move(message)}};
}

std::vector<PresetDiagnostic> ParseContext::takeWarnings() {
    if (omittedWarnings_ > 0) {
        warnings_.push_back(PresetDiagnostic{
            file_, "", std::to_string(omittedWarnings_) + " more warnings not listed"});
        omittedWarnings_ = 0;
    }
    return std::move(warnings_);
}

Json parseJson(std::string_view text, ParseContext& context) {
    DocumentBuilder builder(context);
    if (Json::sax_parse(text.begin(), text.end(), &builder)) return std::move(builder.document());
    // The SAX parser stops early only through parse_error, which records the error.
    if (!builder.error()) context.fail("", "malformed JSON");
    const DocumentBuilder::Error& error = *builder.error();
    const TextPosition at = textPosition(text, error.byte);
    const std::string where =
        "line " + std::to_string(at.line) + ", column " + std::to_string(at.column);
    if (error.id == kNumberOverflowId) {
        const std::string number = text::cutForMessage(error.token);
        context.fail(error.path, "must be a finite number; " + number +
                                     " is too large for a double (" + where + ")");
    }
    context.fail("", "malformed JSON at " + where + ": " + syntaxReason(error.what));
}

void JsonValue::failType(std::string_view expected) const {
    fail("expected " + std::string(expected) + ", found " + describe(json_));
}

double JsonValue::finiteNumber() const {
    if (!json_.is_number()) failType("a number");
    const double v = json_.get<double>();
    if (!std::isfinite(v)) fail("must be a finite number, found " + formatNumber(v));
    return v;
}

std::int64_t JsonValue::integer() const {
    constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    if (json_.is_number_unsigned()) {
        const auto v = json_.get<std::uint64_t>();
        if (v > kMax)
            fail("expected an integer no larger than " + std::to_string(kMax) + ", found " +
                 describe(json_));
        return static_cast<std::int64_t>(v);
    }
    if (!json_.is_number_integer()) failType("an integer");
    return json_.get<std::int64_t>();
}

std::int64_t JsonValue::integerInRange(std::int64_t lo, std::int64_t hi) const {
    const std::string expected =
        "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    if (!json_.is_number_integer()) failType(expected);
    std::int64_t v = 0;
    if (json_.is_number_unsigned()) {
        // Compared as unsigned: a value above the int64 range is out of range, not an overflow.
        const auto u = json_.get<std::uint64_t>();
        if (hi < 0 || u > static_cast<std::uint64_t>(hi)) failType(expected);
        v = static_cast<std::int64_t>(u);
    } else {
        v = json_.get<std::int64_t>();
    }
    if (v < lo || v > hi) failType(expected);
    return v;
}

double JsonValue::numberInRange(double lo, double hi) const {
    const std::string expected = "a number from " + formatNumber(lo) + " to " + formatNumber(hi);
    if (!json_.is_number()) failType(expected);
    const double v = finiteNumber();
    if (!(v >= lo && v <= hi)) failType(expected);
    return v;
}

bool JsonValue::boolean() const {
    if (!json_.is_boolean()) failType("a boolean (true or false)");
    return json_.get<bool>();
}

std::string JsonValue::string() const {
    if (!json_.is_string()) failType("a string");
    return json_.get<std::string>();
}

std::vector<JsonValue> JsonValue::elements() const {
    if (!json_.is_array()) failType("an array");
    std::vector<JsonValue> elements;
    elements.reserve(json_.size());
    for (std::size_t i = 0; i < json_.size(); ++i)
        elements.emplace_back(json_[i], elementPath(path_, i), context_);
    return elements;
}

void JsonValue::readFiniteNumbers(double* out, std::size_t count, std::string_view layout) const {
    if (!json_.is_array() || json_.size() != count)
        failType("an array of " + std::to_string(count) + " numbers " + std::string(layout));
    for (std::size_t i = 0; i < count; ++i)
        out[i] = JsonValue(json_[i], elementPath(path_, i), context_).finiteNumber();
}

JsonObject JsonValue::object() const {
    if (!json_.is_object()) failType("an object");
    return JsonObject(*this);
}

std::optional<JsonValue> JsonObject::optional(std::string_view key) {
    known_.emplace_back(key);
    const Json& json = value_.json();
    const auto it = json.find(known_.back());
    if (it == json.end()) return std::nullopt;
    return JsonValue(*it, childPath(value_.path(), key), value_.context_);
}

JsonValue JsonObject::required(std::string_view key, std::string_view expected) {
    if (std::optional<JsonValue> field = optional(key)) return *std::move(field);
    value_.context_.fail(childPath(value_.path(), key),
                         "missing field; expected " + std::string(expected));
}

void JsonObject::warnUnknownFields() const {
    std::string knownList;
    for (const std::string& key : known_)
        knownList += (knownList.empty() ? "" : ", ") + key;
    const Json& json = value_.json();
    for (auto it = json.begin(); it != json.end(); ++it) {
        if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
        value_.context_.warn(childPath(value_.path(), it.key()),
                             "unknown field, ignored; the fields known here are " + knownList);
    }
}

}  // namespace motionlab::preset_json
