#include "text/format.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace motionlab::text {

namespace {

// Longest string quoted in full in a message; longer ones are cut.
constexpr std::size_t kMaxQuotedLength = 40;

bool isContinuationByte(char c) {
    return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

bool isIdentifier(std::string_view key) {
    const auto letter = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    };
    const auto letterOrDigit = [&](char c) { return letter(c) || (c >= '0' && c <= '9'); };
    return !key.empty() && letter(key[0]) && std::all_of(key.begin() + 1, key.end(), letterOrDigit);
}

// s as a JSON string literal: quoted, escaped, invalid UTF-8 replaced by U+FFFD.
std::string jsonString(std::string_view s) {
    return nlohmann::json(std::string(s))
        .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// s cut to about kMaxQuotedLength bytes at a character boundary; wasCut tells whether it was.
std::string_view cut(std::string_view s, bool& wasCut) {
    wasCut = s.size() > kMaxQuotedLength;
    if (!wasCut) return s;
    std::size_t n = kMaxQuotedLength;
    while (n > 0 && isContinuationByte(s[n]))
        --n;
    return s.substr(0, n);
}

}  // namespace

std::string formatNumber(double v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    if (ec != std::errc()) return "?";  // cannot happen: 32 bytes hold every double
    return std::string(buffer, end);
}

void appendNumber(std::string& out, double v) {
    if (!std::isfinite(v)) {
        out += "null";
        return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, result.ptr);
}

std::string childPath(std::string_view parent, std::string_view key) {
    std::string path(parent);
    appendChildPath(path, key);
    return path;
}

std::string elementPath(std::string_view parent, std::size_t index) {
    std::string path(parent);
    appendElementPath(path, index);
    return path;
}

void appendChildPath(std::string& path, std::string_view key) {
    if (isIdentifier(key)) {
        if (!path.empty()) path += '.';
        path += key;
    } else {
        path += '[';
        path += jsonString(key);
        path += ']';
    }
}

void appendElementPath(std::string& path, std::size_t index) {
    char digits[24];
    const auto result = std::to_chars(digits, digits + sizeof digits, index);
    path += '[';
    path.append(digits, result.ptr);
    path += ']';
}

std::string joinPath(std::string_view parent, std::string_view relative) {
    std::string path(parent);
    if (!relative.empty() && relative[0] != '.' && relative[0] != '[' && !path.empty()) path += '.';
    path += relative;
    return path;
}

std::string cutForMessage(std::string_view s) {
    bool wasCut = false;
    std::string text(cut(s, wasCut));
    if (wasCut) text += "...";
    return text;
}

std::string quoteForMessage(std::string_view s) {
    bool wasCut = false;
    std::string text = jsonString(cut(s, wasCut));
    if (wasCut) text += "...";
    return text;
}

}  // namespace motionlab::text
