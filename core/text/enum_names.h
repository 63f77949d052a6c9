// Tables of an enum's names, as presets, messages and menus spell them: the one way core/ maps an
// enum to its name and back (motion/spec.cpp, bugs/spec.cpp). Header only.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace motionlab::text {

template <class Enum>
struct EnumName {
    Enum value;
    std::string_view name;
};

// The name of value in names, or fallback for a value the table does not hold (possible only
// through a cast).
template <class Enum, std::size_t N>
constexpr std::string_view nameOf(const std::array<EnumName<Enum>, N>& names, Enum value,
                                  std::string_view fallback = {}) {
    for (const auto& entry : names)
        if (entry.value == value) return entry.name;
    return fallback;
}

// The value named name (case-sensitive), or nothing.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> valueOf(const std::array<EnumName<Enum>, N>& names,
                                      std::string_view name) {
    for (const auto& entry : names)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

// Whether names holds value.
template <class Enum, std::size_t N>
constexpr bool known(const std::array<EnumName<Enum>, N>& names, Enum value) {
    return !nameOf(names, value).empty();
}

}  // namespace motionlab::text
