// Shared helpers for the preset tests: parsing under a test label, small valid documents to vary
// one field of, assertions on diagnostics, bit-exact comparison of presets, and reading files
// (the shipped presets among them).
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "preset/preset.h"

namespace motionlab::test {

inline constexpr const char* kLabel = "test.json";

inline PresetLoadResult parse(const std::string& text) {
    return parsePreset(text, kLabel);
}

// A valid preset whose motion section holds the given key poses array and extra fields.
inline std::string withKeyPoses(const std::string& keyPoses, const std::string& motionExtra = "") {
    return R"({"format": "motionlab-preset", "version": 1, "name": "t", "motion": {"keyposes": )" +
           keyPoses + motionExtra + "}}";
}

// A valid preset whose first key pose has the given position and rotation texts.
inline std::string withFirstKeyPose(const std::string& position, const std::string& rotation) {
    return withKeyPoses(R"([{"position": )" + position + R"(, "rotation": )" + rotation +
                        R"(}, {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}])");
}

// A valid preset with the given header fields (format, version, name) and a valid motion.
inline std::string withHeader(const std::string& header) {
    return "{" + header +
           R"(, "motion": {"keyposes": [{"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
                                        {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]}})";
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// Asserts that parsing failed with an error on the test file, at path, whose message contains
// every one of parts.
inline void expectError(const PresetLoadResult& result, const std::string& path,
                        std::initializer_list<std::string> parts) {
    ASSERT_FALSE(result.ok()) << path;
    ASSERT_TRUE(result.error.has_value());
    EXPECT_EQ(result.error->file, kLabel);
    EXPECT_EQ(result.error->path, path) << result.error->message;
    for (const std::string& part : parts)
        EXPECT_TRUE(contains(result.error->message, part))
            << "message: " << result.error->message << "\nexpected to contain: " << part;
}

inline bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Bit-exact equality of two presets, field by field.
inline void expectBitExact(const Preset& a, const Preset& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.motion.closed, b.motion.closed);
    EXPECT_EQ(a.motion.interpolation, b.motion.interpolation);
    EXPECT_EQ(a.motion.subdivision.scheme, b.motion.subdivision.scheme);
    EXPECT_EQ(a.motion.subdivision.levels, b.motion.subdivision.levels);
    EXPECT_TRUE(sameBits(a.motion.subdivision.s, b.motion.subdivision.s))
        << a.motion.subdivision.s << " vs " << b.motion.subdivision.s;
    ASSERT_EQ(a.motion.keyPoses.size(), b.motion.keyPoses.size());
    for (std::size_t i = 0; i < a.motion.keyPoses.size(); ++i) {
        const KeyPose& p = a.motion.keyPoses[i];
        const KeyPose& q = b.motion.keyPoses[i];
        for (int c = 0; c < 3; ++c)
            EXPECT_TRUE(sameBits(p.position[c], q.position[c]))
                << "key pose " << i << " [" << c << "]";
        for (int c = 0; c < 4; ++c)
            EXPECT_TRUE(sameBits(p.rotation[c], q.rotation[c])) << "key pose " << i << " q" << c;
        EXPECT_EQ(p.time.has_value(), q.time.has_value()) << "key pose " << i << " time";
        if (p.time && q.time) {
            EXPECT_TRUE(sameBits(*p.time, *q.time)) << "key pose " << i << " time";
        }
    }
}

// The whole content of a file.
inline std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The presets shipped with motionlab (MOTIONLAB_SOURCE_DIR is the source tree).
inline const std::filesystem::path kPresetFolder =
    std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets";

}  // namespace motionlab::test
