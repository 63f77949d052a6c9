#include "preset/json_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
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

// The fields of one object as nlohmann's ordered_json keeps them: a vector in file order.
using Fields = Json::object_t::Container;

// Finds the field of an object by key in logarithmic time once the object has many fields:
// ordered_json itself searches linearly, which made an object of n keys cost n^2 to build.
// It holds the fields' positions, ordered by key; the keys stay in the object.
class FieldIndex {
  public:
    explicit FieldIndex(const Fields& fields) : byKey_(KeyLess{&fields}) {
        for (std::size_t i = 0; i < fields.size(); ++i)
            byKey_.insert(i);
    }
    std::optional<std::size_t> find(std::string_view key) const {
        const auto it = byKey_.find(key);
        if (it == byKey_.end()) return std::nullopt;
        return *it;
    }
    // Adds the field at position i, whose key is not in the index yet.
    void add(std::size_t i) { byKey_.insert(i); }

  private:
    struct KeyLess {
        using is_transparent = void;
        const Fields* fields;  // the object's heap storage, which does not move while it is open
        std::string_view key(std::size_t i) const { return (fields->begin() + i)->first; }
        bool operator()(std::size_t a, std::size_t b) const { return key(a) < key(b); }
        bool operator()(std::size_t a, std::string_view b) const { return key(a) < b; }
        bool operator()(std::string_view a, std::size_t b) const { return a < key(b); }
    };
    std::set<std::size_t, KeyLess> byKey_;
};

// Builds the document from nlohmann's SAX events. Unlike nlohmann's own DOM parser it knows
// the JSON path of the value being read, so a number overflow can name its field, and it
// notices a key repeated within one object. Nesting depth costs heap, not stack. Every event
// costs constant time, or logarithmic in the number of fields of its object for a key (so a
// document of any shape is built in time about linear in its size); the path is built only
// when a message reports it, in time linear in its length.
class DocumentBuilder final : public nlohmann::json_sax<Json> {
  public:
    struct Error {
        std::size_t byte = 0;            // nlohmann's 1-based offset of the last character read
        std::string token;               // the last token read
        int id = 0;                      // nlohmann's exception id
        std::string what;                // nlohmann's message
        std::string path;                // JSON path of the value being read, for a number overflow
        std::size_t depthBelowPath = 0;  // when the value is in a container that is not kept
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
        // Only a number overflow reports the path; a syntax error reports line and column.
        error_ = Error{byte,
                       token,
                       ex.id,
                       ex.what(),
                       ex.id == kNumberOverflowId ? pathOfNextValue() : std::string(),
                       hiddenDepth_};
        return false;
    }

  private:
    // An object's index is made once it has this many fields; smaller ones are searched.
    static constexpr std::size_t kIndexedFields = 16;
    // Containers nested deeper than this are kept empty: no section reads below depth 8, and
    // a deep nest (a 64 MiB file of "[") then costs nlohmann's one bit a level, not a
    // hundred bytes.
    static constexpr std::size_t kMaxKeptDepth = 64;

    struct OpenContainer {
        Json* json;         // stays valid: a container is not changed while a child is open
        std::size_t field;  // for an object: the position of the field being read
        std::unique_ptr<FieldIndex> index;  // for an object of many fields
    };

    static Fields& fieldsOf(Json& object) { return *object.get_ptr<Json::object_t*>(); }
    std::optional<std::size_t> findField(OpenContainer& top, std::string_view key);

    Json& place(Json value);
    bool add(Json value) {
        if (hiddenDepth_ == 0) place(std::move(value));
        return true;
    }
    bool open(Json container) {
        if (hiddenDepth_ > 0 || open_.size() == kMaxKeptDepth) {
            // Kept as an empty container where its parent is kept, so that the parent's size
            // and the container's type are right; nothing below it is kept.
            if (hiddenDepth_++ == 0) place(std::move(container));
            return true;
        }
        open_.push_back(OpenContainer{&place(std::move(container)), 0, nullptr});
        return true;
    }
    bool close() {
        if (hiddenDepth_ > 0)
            --hiddenDepth_;
        else
            open_.pop_back();
        return true;
    }
    std::string pathOfNextValue() const;

    ParseContext& context_;
    Json document_;
    std::vector<OpenContainer> open_;
    std::size_t hiddenDepth_ = 0;  // open containers below the kept ones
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
    Json& slot = (fieldsOf(*top.json).begin() + top.field)->second;
    slot = std::move(value);
    return slot;
}

std::optional<std::size_t> DocumentBuilder::findField(OpenContainer& top, std::string_view key) {
    const Fields& fields = fieldsOf(*top.json);
    if (top.index) return top.index->find(key);
    for (std::size_t i = 0; i < fields.size(); ++i)
        if ((fields.begin() + i)->first == key) return i;
    return std::nullopt;
}

bool DocumentBuilder::key(string_t& key) {
    if (hiddenDepth_ > 0) return true;
    OpenContainer& top = open_.back();
    if (const std::optional<std::size_t> existing = findField(top, key)) {
        top.field = *existing;
        // The path costs O(depth) to build, so it is only built while warnings are still kept.
        if (context_.warningsFull())
            context_.warnOmitted();
        else
            context_.warn(pathOfNextValue(), "duplicate field; only the last one is used");
        return true;
    }
    // Appended to the vector directly: ordered_map's own emplace searches it first.
    Fields& fields = fieldsOf(*top.json);
    fields.emplace_back(std::move(key), Json());
    top.field = fields.size() - 1;
    if (top.index)
        top.index->add(top.field);
    else if (fields.size() >= kIndexedFields)
        top.index = std::make_unique<FieldIndex>(fields);
    return true;
}

// The path of the value about to be placed: every open container but the innermost holds
// its open child last; the innermost receives the next value. Below the kept containers, the
// path of the outermost container not kept. Appended in place, so a path of depth d costs
// O(d), not the O(d^2) of copying it at every level.
std::string DocumentBuilder::pathOfNextValue() const {
    std::string path;
    for (std::size_t i = 0; i < open_.size(); ++i) {
        const OpenContainer& c = open_[i];
        if (c.json->is_object()) {
            text::appendChildPath(path, (fieldsOf(*c.json).begin() + c.field)->first);
        } else {
            const bool innermost = i + 1 == open_.size() && hiddenDepth_ == 0;
            text::appendElementPath(path, innermost ? c.json->size() : c.json->size() - 1);
        }
    }
    return path;
}

}  // namespace

void ParseContext::warn(std::string path, std::string message) {
    if (warningsFull()) {
        warnOmitted();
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
        if (error.depthBelowPath > 0)
            context.fail(error.path, "holds a number too large for a double, " + number + ", " +
                                         std::to_string(error.depthBelowPath) +
                                         " levels further down (" + where + ")");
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

namespace {

// True for a whole number beyond 64 bits (18446744073709551616, -1e30), which nlohmann reads
// as a double.
bool isIntegerBeyond64Bits(const Json& json) {
    if (!json.is_number_float()) return false;
    const double v = json.get<double>();
    return std::isfinite(v) && v == std::trunc(v) && std::abs(v) >= 0x1p63;
}

}  // namespace

std::int64_t JsonValue::integer() const {
    constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
    constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
    const auto failOutOfRange = [&] {
        fail("expected an integer from " + std::to_string(kMin) + " to " + std::to_string(kMax) +
             ", found " + describe(json_) + ", which is out of range");
    };
    if (json_.is_number_unsigned()) {
        const auto v = json_.get<std::uint64_t>();
        if (v > static_cast<std::uint64_t>(kMax)) failOutOfRange();
        return static_cast<std::int64_t>(v);
    }
    if (isIntegerBeyond64Bits(json_)) failOutOfRange();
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
        // Past the cap the warning is only counted, so its path is not built.
        if (value_.context_.warningsFull()) {
            value_.context_.warnOmitted();
            continue;
        }
        value_.context_.warn(childPath(value_.path(), it.key()),
                             "unknown field, ignored; the fields known here are " + knownList);
    }
}

}  // namespace motionlab::preset_json
