// Randomised robustness of the preset reader: mutated presets (flipped, inserted, deleted and
// replaced bytes, spliced fields, extreme numbers) never throw and never crash; each is either a
// valid preset whose key poses are unit and finite (or whose bug world passes validate(), or whose
// Twister handles make a warp), or an error that names the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "bugs/world.h"
#include "geometry/twister.h"
#include "math/quaternion.h"
#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using motionlab::test::kPresetFolder;
using motionlab::test::readText;

namespace {

std::string readShipped(const std::string& name) {
    return readText(kPresetFolder / name);
}

// Fragments a hostile or careless editor might leave in a file.
const std::vector<std::string> kFragments = {
    "1e999",
    "-1e999",
    "NaN",
    "Infinity",
    "null",
    "true",
    "\"\"",
    "[]",
    "{}",
    "0",
    "-0",
    "1e-400",
    "\"keyposes\"",
    "\"rotation\": [0, 0, 0, 0]",
    "\"position\": [1, 2]",
    ",",
    ":",
    "[",
    "]",
    "{",
    "}",
    "\"",
    "\\u0000",
    "\xff\xfe",
    "9007199254740993",
    "\"version\": 99",
};

}  // namespace

TEST(PresetFuzz, MutatedPresetsLoadOrFailCleanly) {
    const std::string original = readShipped("flying-path.json");
    ASSERT_FALSE(original.empty());
    std::mt19937_64 engine(2026);
    const auto below = [&](std::size_t n) { return static_cast<std::size_t>(engine() % n); };
    int loaded = 0, failed = 0;
    for (int round = 0; round < 4000; ++round) {
        std::string text = original;
        const int edits = 1 + static_cast<int>(below(4));
        for (int e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t at = below(text.size());
            switch (below(5)) {
                case 0:
                    text[at] = static_cast<char>(engine() & 0xff);
                    break;
                case 1:
                    text.erase(at, 1 + below(8));
                    break;
                case 2:
                    text.insert(at, kFragments[below(kFragments.size())]);
                    break;
                case 3:
                    text.replace(at, std::min<std::size_t>(1 + below(6), text.size() - at),
                                 kFragments[below(kFragments.size())]);
                    break;
                default:
                    text.resize(at);
                    break;
            }
        }
        PresetLoadResult r;
        ASSERT_NO_THROW(r = parsePreset(text, "fuzz.json"));
        if (r.ok()) {
            ++loaded;
            ASSERT_GE(r.preset->motion.keyPoses.size(), 2u);
            for (const KeyPose& k : r.preset->motion.keyPoses) {
                ASSERT_TRUE(std::isfinite(k.position.x) && std::isfinite(k.position.y) &&
                            std::isfinite(k.position.z));
                ASSERT_TRUE(isUnit(k.rotation, 1e-9));
            }
        } else {
            ++failed;
            ASSERT_EQ(r.error->file, "fuzz.json");
            ASSERT_FALSE(r.error->message.empty());
        }
    }
    // Both outcomes occur: the mutations are neither all harmless nor all fatal.
    EXPECT_GT(loaded, 100);
    EXPECT_GT(failed, 1000);
}

namespace {

// original with one to three edits: a run of up to six bytes replaced by a fragment, or a byte
// replaced by a random one.
std::string mutated(const std::string& original, std::mt19937_64& engine) {
    const auto below = [&](std::size_t n) { return static_cast<std::size_t>(engine() % n); };
    std::string text = original;
    const int edits = 1 + static_cast<int>(below(3));
    for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = below(text.size());
        if (below(2) == 0) {
            text.replace(at, std::min<std::size_t>(1 + below(6), text.size() - at),
                         kFragments[below(kFragments.size())]);
        } else {
            text[at] = static_cast<char>(engine() & 0xff);
        }
    }
    return text;
}

}  // namespace

TEST(PresetFuzz, MutatedBugPresetsLoadAsValidWorldsOrFailCleanly) {
    const std::string original = readShipped("sumo-brawl.json");
    ASSERT_FALSE(original.empty());
    std::mt19937_64 engine(2027);
    int loaded = 0, failed = 0;
    for (int round = 0; round < 2000; ++round) {
        const std::string text = mutated(original, engine);
        PresetLoadResult r;
        ASSERT_NO_THROW(r = parsePreset(text, "fuzz.json"));
        if (r.ok()) {
            ++loaded;
            // Whatever loads is a world the simulation accepts.
            if (r.preset->bugs) {
                ASSERT_FALSE(validate(*r.preset->bugs).has_value());
            } else {
                ASSERT_TRUE(r.preset->hasMotion());
            }
        } else {
            ++failed;
            ASSERT_EQ(r.error->file, "fuzz.json");
            ASSERT_FALSE(r.error->message.empty());
        }
    }
    EXPECT_GT(loaded, 50);
    EXPECT_GT(failed, 500);
}

TEST(PresetFuzz, MutatedTwisterPresetsLoadAsValidWarpsOrFailCleanly) {
    const std::string original = readShipped("twister-spork.json");
    ASSERT_FALSE(original.empty());
    std::mt19937_64 engine(2031);
    int loaded = 0, failed = 0;
    for (int round = 0; round < 2000; ++round) {
        const std::string text = mutated(original, engine);
        PresetLoadResult r;
        ASSERT_NO_THROW(r = parsePreset(text, "fuzz.json"));
        if (r.ok()) {
            ++loaded;
            ASSERT_FALSE(validate(*r.preset, "fuzz.json").has_value());
            if (!r.preset->twister) continue;  // a mutated key that made the section unknown
            // Whatever loads is a warp that takes its handles and moves points to finite places.
            TwisterWarp warp;
            ASSERT_FALSE(warp.assign(twisterHandles(*r.preset->twister)).has_value());
            for (const Vec3& p : {Vec3(0.0, 1.0, 0.0), Vec3(0.3, 0.9, 0.1), Vec3(0.0, -1.0, 0.0)}) {
                const Vec3 q = warp.apply(p);
                ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
            }
        } else {
            ++failed;
            ASSERT_EQ(r.error->file, "fuzz.json");
            ASSERT_FALSE(r.error->message.empty());
        }
    }
    // A small file of few harmless bytes: most mutations break it, some load.
    EXPECT_GT(loaded, 20);
    EXPECT_GT(failed, 1000);
}
