#include "preset/json.h"

#include <algorithm>

namespace motionlab::preset_json {

namespace {

void appendReadable(std::string& out, const Json& value, int depth) {
    const auto newline = [&out](int level) {
        out += '\n';
        out.append(static_cast<std::size_t>(2 * level), ' ');
    };
    if (value.is_object()) {
        if (value.empty()) {
            out += "{}";
            return;
        }
        out += '{';
        bool first = true;
        for (const auto& [key, field] : value.items()) {
            if (!first) out += ',';
            first = false;
            newline(depth + 1);
            out += Json(key).dump(-1, ' ', false, Json::error_handler_t::replace);
            out += ": ";
            appendReadable(out, field, depth + 1);
        }
        newline(depth);
        out += '}';
        return;
    }
    if (value.is_array()) {
        const bool scalars = std::none_of(value.begin(), value.end(),
                                          [](const Json& e) { return e.is_structured(); });
        out += '[';
        bool first = true;
        for (const Json& element : value) {
            if (!first) out += scalars ? ", " : ",";
            first = false;
            if (!scalars) newline(depth + 1);
            appendReadable(out, element, depth + 1);
        }
        if (!scalars && !value.empty()) newline(depth);
        out += ']';
        return;
    }
    out += value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

std::string dumpReadable(const Json& value) {
    std::string out;
    appendReadable(out, value, 0);
    return out;
}

}  // namespace motionlab::preset_json
