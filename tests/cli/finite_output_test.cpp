// Every command's output is finite for every preset that validates: random valid presets at the
// bounds (coordinates at and near +-kMaxCoordinate, extreme rotations, tiny and huge distances
// between key poses, every scheme and level, times up to kMaxKeyTime, bug worlds at their
// ranges' ends) through every command of motionlab-cli, run in-process, whose every number must
// be finite (no null where a number belongs). And eval at u = 0 is key pose 0, exactly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cli.h"
#include "math/quaternion.h"
#include "preset/preset.h"
#include "support/test_support.h"

using namespace motionlab;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Output {
    int exitCode = -1;
    std::string out, err;
};

Output runCli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    Output r;
    r.exitCode = cli::run(args, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
}

std::string number(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

// Fails on every null or non-finite number in j, except a null at a key in allowedNulls (a
// value that is not a number: analyze's "s" of polyscrew, simulate's "winner" while there is
// none). where says which command and preset.
void expectFinite(const json& j, const std::string& where, const std::string& key = "") {
    if (j.is_null()) {
        EXPECT_TRUE(key == "s" || key == "winner") << where << ": null at \"" << key << "\"";
    } else if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << where << ": " << key;
    } else if (j.is_object()) {
        for (const auto& [k, v] : j.items())
            expectFinite(v, where, k);
    } else if (j.is_array()) {
        for (const json& v : j)
            expectFinite(v, where, key);
    }
}

// Parses JSON (or, with lines, JSON Lines) output, failing on text that is not JSON.
void expectFiniteJson(const std::string& text, const std::string& where, bool lines = false) {
    std::vector<std::string> documents;
    if (lines) {
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            documents.push_back(line);
    } else {
        documents.push_back(text);
    }
    for (const std::string& document : documents) {
        const json j = json::parse(document, nullptr, false);
        ASSERT_FALSE(j.is_discarded()) << where << ": not JSON: " << document.substr(0, 200);
        expectFinite(j, where);
    }
}

// Every field after the header of eval's CSV is a finite number.
void expectFiniteCsv(const std::string& text, const std::string& where) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
        std::size_t begin = 0;
        while (begin <= line.size()) {
            const std::size_t end = std::min(line.find(',', begin), line.size());
            double v = 0.0;
            const auto [ptr, ec] = std::from_chars(line.data() + begin, line.data() + end, v);
            EXPECT_TRUE(ec == std::errc() && ptr == line.data() + end && std::isfinite(v))
                << where << ": " << line;
            begin = end + 1;
        }
    }
}

// The bytes of a base64 text (RFC 4648, with padding).
std::string decodeBase64(std::string_view text) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::string bytes;
    unsigned bits = 0;
    int count = 0;
    for (const char c : text) {
        const int v = value(c);
        if (v < 0) break;  // '=' padding ends it
        bits = (bits << 6) | static_cast<unsigned>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            bytes.push_back(static_cast<char>((bits >> count) & 0xFF));
        }
    }
    return bytes;
}

// An exported .gltf: every number of its JSON finite, and every float of its embedded buffer
// that an accessor reads (componentType FLOAT) finite.
void expectFiniteGltf(const fs::path& file, const std::string& where) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const json doc = json::parse(text.str(), nullptr, false);
    ASSERT_FALSE(doc.is_discarded()) << where << ": not JSON";
    expectFinite(doc, where);
    const std::string uri = doc.at("buffers").at(0).at("uri").get<std::string>();
    const std::string prefix = "data:application/octet-stream;base64,";
    ASSERT_TRUE(uri.starts_with(prefix)) << where;
    const std::string buffer = decodeBase64(std::string_view(uri).substr(prefix.size()));
    ASSERT_EQ(buffer.size(), doc["buffers"][0].at("byteLength").get<std::size_t>()) << where;
    constexpr int kFloat = 5126;
    for (const json& accessor : doc.at("accessors")) {
        if (accessor.at("componentType").get<int>() != kFloat) continue;
        const json& view = doc.at("bufferViews").at(accessor.at("bufferView").get<std::size_t>());
        const std::size_t viewBegin = view.value("byteOffset", std::size_t{0});
        const std::size_t begin = viewBegin + accessor.value("byteOffset", std::size_t{0});
        const std::size_t end = viewBegin + view.at("byteLength").get<std::size_t>();
        ASSERT_LE(end, buffer.size()) << where;
        for (std::size_t at = begin; at + 4 <= end; at += 4) {
            float f = 0.0f;
            std::memcpy(&f, buffer.data() + at, 4);
            if (!std::isfinite(f)) {
                ADD_FAILURE() << where << ": a float that is not finite at byte " << at;
                return;
            }
        }
    }
}

// Random values at and near the ends of ranges.
class Extremes {
  public:
    explicit Extremes(std::uint64_t seed) : random_(seed) {}

    double uniform(double lo, double hi) { return random_.uniform(lo, hi); }
    int integer(int lo, int hi) {  // lo .. hi
        return std::min(hi, lo + static_cast<int>(uniform(0.0, 1.0) * (hi - lo + 1)));
    }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }

    // A number in [lo, hi]: often an end, just inside an end, zero (if inside) or tiny.
    double in(double lo, double hi) {
        switch (integer(0, 6)) {
            case 0:
                return lo;
            case 1:
                return hi;
            case 2:
                return std::nextafter(hi, lo);
            case 3:
                return lo + (hi - lo) * 1e-12;
            case 4:
                return lo <= 0.0 && hi >= 0.0 ? (chance(0.5) ? 0.0 : 1e-300) : lo;
            default:
                return uniform(lo, hi);
        }
    }

    // A unit rotation: identity, a half turn (w = 0), nearly a half turn, a tiny turn, a
    // turn about a coordinate axis, or random; either sign.
    Quat rotation() {
        Quat q;
        switch (integer(0, 5)) {
            case 0:
                q = Quat(1, 0, 0, 0);
                break;
            case 1:
                q = Quat(0, axis());
                break;
            case 2:
                q = turn(kPi - 1e-12);
                break;
            case 3:
                q = turn(1e-15);
                break;
            case 4:
                q = turn(uniform(-kPi, kPi));
                break;
            default:
                q = random_.quat();
                break;
        }
        q = glm::normalize(q);
        return chance(0.5) ? -q : q;
    }

  private:
    Vec3 axis() {
        switch (integer(0, 3)) {
            case 0:
                return {1, 0, 0};
            case 1:
                return {0, 0, -1};
            default:
                return random_.unitVec();
        }
    }
    Quat turn(double angle) {
        const Vec3 a = axis();
        return Quat(std::cos(angle / 2), std::sin(angle / 2) * a);
    }

    test::Random random_;
};

// A valid motion: every kind of extreme placement, rotation, timing and setting.
MotionSpec extremeMotion(Extremes& x) {
    MotionSpec spec;
    const int m = x.integer(kMinKeyPoses, 6);
    const int placement = x.integer(0, 5);
    const Vec3 base(x.in(-kMaxCoordinate, kMaxCoordinate), x.in(-kMaxCoordinate, kMaxCoordinate),
                    x.in(-kMaxCoordinate, kMaxCoordinate));
    for (int i = 0; i < m; ++i) {
        Vec3 p;
        switch (placement) {
            case 0:  // opposite corners, as far apart as the bound allows
                p = (i % 2 == 0 ? 1.0 : -1.0) *
                    Vec3(kMaxCoordinate, -kMaxCoordinate, x.chance(0.5) ? kMaxCoordinate : 0.0);
                break;
            case 1:  // identical
                p = base;
                break;
            case 2:  // a hair apart, near the bound
                p = Vec3(kMaxCoordinate - i * 1e-10, -kMaxCoordinate + i * 1e-10, base.z);
                break;
            case 3:  // a hair apart, near the origin
                p = Vec3(i * 1e-300, 0.0, -i * 1e-300);
                break;
            default:
                for (int c = 0; c < 3; ++c)
                    p[c] = x.in(-kMaxCoordinate, kMaxCoordinate);
                break;
        }
        const Quat q = placement == 1 && x.chance(0.5) ? Quat(1, 0, 0, 0) : x.rotation();
        spec.keyPoses.emplace_back(p, q);
    }
    if (x.chance(0.4)) {  // times: from 0 (or later) up to kMaxKeyTime, some a hair apart
        double t = x.chance(0.5) ? 0.0 : x.uniform(0.0, 10.0);
        for (int i = 0; i < m; ++i) {
            const bool last = i == m - 1;
            spec.keyPoses[static_cast<std::size_t>(i)].time =
                last && x.chance(0.6) ? kMaxKeyTime : t;
            t = x.chance(0.3) ? std::nextafter(t, kMaxKeyTime) : t + x.uniform(1e-9, 1e5);
        }
        // Strictly increasing, within the bound.
        for (int i = 1; i < m; ++i) {
            auto& prev = spec.keyPoses[static_cast<std::size_t>(i - 1)].time;
            auto& time = spec.keyPoses[static_cast<std::size_t>(i)].time;
            *time = std::min(*time, kMaxKeyTime);
            if (!(*time > *prev)) *time = std::nextafter(*prev, kMaxKeyTime);
        }
    }
    spec.closed = x.chance(0.5);
    spec.interpolation = x.chance(0.7) ? Interpolation::Screw : Interpolation::Decoupled;
    spec.subdivision.scheme = kSchemes[static_cast<std::size_t>(x.integer(0, 4))];
    spec.subdivision.levels = x.integer(0, kMaxLevels);
    spec.subdivision.s = x.in(kMinJSplineS, kMaxJSplineS);
    return spec;
}

Vec2 extremePoint(Extremes& x) {
    const ValueRange r = bug_limits::kCoordinate;
    return Vec2(x.in(r.lo, r.hi), x.in(r.lo, r.hi));
}

double extremeIn(Extremes& x, ValueRange r) {
    return x.in(r.lo, r.hi);
}

// A bug world with values at the ends of their ranges (it may fail validate(): the caller
// keeps those that pass).
BugWorldSpec extremeWorld(Extremes& x) {
    BugWorldSpec spec;
    for (const NumberField<BugPhysics>& f : kPhysicsFields)
        if (x.chance(0.5)) spec.physics.*f.member = extremeIn(x, f.range);
    for (const NumberField<GaitParams>& f : kGaitFields)
        if (x.chance(0.5)) spec.gait.*f.member = extremeIn(x, f.range);
    spec.gait.legs = x.chance(0.5) ? x.integer(bug_limits::kMinLegs, bug_limits::kMaxLegs)
                                   : (x.chance(0.5) ? bug_limits::kMinLegs : bug_limits::kMaxLegs);
    spec.gait.mapping = kSwingMappings[x.integer(0, 2)];
    spec.gait.coordination = kLegCoordinations[x.integer(0, 2)];
    spec.dt = extremeIn(x, bug_limits::kDt);
    spec.seed = x.chance(0.3) ? static_cast<std::uint64_t>(bug_limits::kMaxSeed)
                              : static_cast<std::uint64_t>(x.integer(0, 1000));
    if (x.chance(0.6)) spec.ring = Ring{extremePoint(x), extremeIn(x, bug_limits::kRingRadius)};
    for (int i = x.integer(0, 2); i > 0; --i)
        spec.trees.push_back(Tree{extremePoint(x), extremeIn(x, bug_limits::kTreeRadius)});
    const int bugs = x.integer(1, 5);
    for (int i = 0; i < bugs; ++i) {
        BugSpec bug;
        bug.behavior = kBehaviors[x.integer(0, 4)];
        // Masses at the ends, but heavy enough for the head's spring: dt^2 gain < 2 mass.
        bug.mass = std::max(extremeIn(x, bug_limits::kMass),
                            spec.dt * spec.dt * spec.physics.attractionGain);
        bug.position = x.chance(0.3) && i > 0 ? spec.bugs[0].position : extremePoint(x);
        bug.heading = extremeIn(x, bug_limits::kHeading);
        bug.steering = x.chance(0.5) ? SteeringMode::Guided : SteeringMode::Spring;
        if (bug.behavior == Behavior::Controlled) {
            switch (x.integer(0, 3)) {
                case 0:
                    bug.target = extremePoint(x);
                    break;
                case 1:
                    for (int k = x.integer(1, 3); k > 0; --k)
                        bug.waypoints.push_back(extremePoint(x));
                    break;
                case 2: {
                    BugPath path;
                    for (int k = x.integer(2, 4); k > 0; --k)
                        path.keyPoses.push_back(
                            PathKeyPose{extremePoint(x), extremeIn(x, bug_limits::kHeading)});
                    path.closed = x.chance(0.5);
                    path.speed = extremeIn(x, bug_limits::kPathSpeed);
                    bug.path = path;
                    break;
                }
                default:
                    break;
            }
        }
        spec.bugs.push_back(bug);
    }
    for (std::size_t i = 0; i < spec.bugs.size(); ++i) {
        const BugSpec& bug = spec.bugs[i];
        if (bug.behavior != Behavior::Controlled || bug.path || !x.chance(0.5)) continue;
        BugRecording recording;
        recording.bug = i;
        for (int k = x.integer(1, 6); k > 0; --k)
            recording.targets.push_back(x.chance(0.2) ? std::optional<Vec2>{}
                                                      : std::optional<Vec2>{extremePoint(x)});
        spec.recording = recording;
        break;
    }
    return spec;
}

// The preset with a moving box or sphere and two obstacles (a box and a sphere) at random key
// poses, sizes and turns at and near the ends of their ranges.
Preset withExtremeScene(Preset preset, std::uint64_t seed) {
    Extremes x(seed);
    auto shape = [&](bool box) {
        ShapeSpec s;
        s.kind = box ? ShapeKind::Box : ShapeKind::Sphere;
        for (int c = 0; c < 3; ++c)
            s.size[c] = x.in(kMinShapeLength, kMaxShapeLength);
        s.radius = x.in(kMinShapeLength, kMaxShapeLength);
        if (!box) s.subdivision = x.integer(0, 2);
        return s;
    };
    preset.object = shape(x.chance(0.5));
    SceneSpec scene;
    const std::vector<KeyPose>& keys = preset.motion.keyPoses;
    for (const bool box : {true, false}) {
        ObstacleSpec o;
        o.shape = shape(box);
        o.position = keys[static_cast<std::size_t>(x.integer(0, static_cast<int>(keys.size()) - 1))]
                         .position;
        o.rotation = x.rotation();
        scene.obstacles.push_back(o);
    }
    preset.scene = scene;
    return preset;
}

class FiniteOutput : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("motionlab-finite-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Saves the preset (which must validate) and returns its file.
    std::string save(const Preset& preset, int index) {
        char name[32];
        std::snprintf(name, sizeof name, "p%d.json", index);
        const fs::path file = dir_ / name;
        EXPECT_FALSE(savePreset(file, preset).has_value());
        return file.string();
    }

    fs::path dir_;
};

}  // namespace

TEST_F(FiniteOutput, EveryCommandPrintsFiniteNumbersForValidMotionsAtTheBounds) {
    Extremes x(20261217);
    constexpr int kPresets = 160;
    for (int n = 0; n < kPresets; ++n) {
        Preset preset;
        preset.motion = extremeMotion(x);
        // Screw motions get a box or sphere moving among obstacles at the key poses, of sizes
        // at the ends of their ranges, for contact (drawn from their own generator, so that the
        // motions are those of the other commands' runs before contact was added).
        const bool screw = preset.motion.interpolation == Interpolation::Screw;
        if (screw) preset = withExtremeScene(std::move(preset), 20261220 + n);
        const std::optional<PresetDiagnostic> invalid = validate(preset, "generated");
        ASSERT_FALSE(invalid.has_value()) << invalid->toString();
        const std::string file = save(preset, n);
        const std::string times = "0," + number(kMaxKeyTime) + "," + number(x.uniform(0, 10)) +
                                  ",1e-300," + number(x.uniform(0, kMaxKeyTime));
        std::vector<std::vector<std::string>> calls = {
            {"validate", file},
            {"eval", file, "--samples", "9"},
            {"eval", file, "--samples", "5", "--format", "csv"},
            {"eval", file, "--times", times},
            {"eval", file, "--times", times, "--duration", x.chance(0.5) ? "0.1" : "1000000"},
            {"screws", file},
            {"screws", file, "--refined"},
            {"refine", file},
            {"analyze", file, "--samples", "7"},
        };
        if (screw) calls.push_back({"contact", file});
        // The export at 5 samples a second, when that is at most 5,000 samples.
        const std::optional<double> lastTime = preset.motion.keyPoses.back().time;
        const std::string csv = (dir_ / "export.csv").string();
        const std::string gltf = (dir_ / "export.gltf").string();
        if (!lastTime || *lastTime <= 1000.0) {
            calls.push_back({"export", file, "--csv", csv, "--gltf", gltf, "--fps", "5"});
            if (!lastTime) calls.push_back({"export", file, "--gltf", gltf, "--duration", "0.001"});
        }
        for (const std::vector<std::string>& call : calls) {
            std::string where = "preset " + std::to_string(n) + ":";
            for (const std::string& a : call)
                where += " " + a;
            const Output r = runCli(call);
            // An export over its limits (key times closer than a float tells apart) is refused
            // with the option that lowers it, exit 2.
            if (call[0] == "export" && r.exitCode == 2 &&
                r.err.find(": --fps: ") != std::string::npos) {
                EXPECT_EQ(r.out, "") << where;
                continue;
            }
            ASSERT_EQ(r.exitCode, 0) << where << "\n" << r.err;
            if (call[0] == "validate") continue;
            if (call[0] == "export") {
                expectFiniteJson(r.out, where, true);
                if (std::find(call.begin(), call.end(), csv) != call.end()) {
                    std::ifstream in(csv);
                    std::stringstream text;
                    text << in.rdbuf();
                    expectFiniteCsv(text.str(), where + " (the CSV)");
                }
                expectFiniteGltf(gltf, where + " (the glTF)");
            } else if (call.back() == "csv") {
                expectFiniteCsv(r.out, where);
            } else {
                expectFiniteJson(r.out, where);
            }
            if (::testing::Test::HasFailure()) return;  // one preset's report is enough
        }

        // eval at u = 0 is key pose 0, exactly, where the motion passes through it: every open
        // motion keeps its first pose, and a closed one at 0 levels (or polyscrew) is its key
        // poses.
        const MotionSpec& spec = preset.motion;
        const bool throughKeyPose0 = !spec.closed || spec.subdivision.scheme == Scheme::Polyscrew ||
                                     spec.subdivision.levels == 0;
        if (!throughKeyPose0) continue;
        const json first = json::parse(runCli({"eval", file, "--samples", "2"}).out)["samples"][0];
        const Pose key0 = spec.keyPoses[0].toPose();
        EXPECT_EQ(first["u"].get<double>(), 0.0);
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(first["position"][c].get<double>(), key0.O[c]) << "preset " << n;
        const Quat q(first["rotation"][3].get<double>(), first["rotation"][0].get<double>(),
                     first["rotation"][1].get<double>(), first["rotation"][2].get<double>());
        EXPECT_TRUE(q == key0.rotation() || q == -key0.rotation())
            << "preset " << n << ": " << schemeName(spec.subdivision.scheme) << ", "
            << spec.subdivision.levels << " levels, " << interpolationName(spec.interpolation);
    }
}

TEST_F(FiniteOutput, SimulateAndValidatePrintFiniteNumbersForValidBugWorldsAtTheBounds) {
    Extremes x(1217);
    int valid = 0;
    for (int n = 0; n < 300 && valid < 100; ++n) {
        Preset preset;
        preset.bugs = extremeWorld(x);
        if (validate(preset, "generated")) continue;  // out of a range the generator ignores
        ++valid;
        if (x.chance(0.3)) preset.motion = extremeMotion(x);
        const std::string file = save(preset, n);
        const std::string where = "world " + std::to_string(n);
        EXPECT_EQ(runCli({"validate", file}).exitCode, 0) << where;
        const Output r = runCli({"simulate", file, "--steps", "30", "--every", "6", "--threads",
                                 x.chance(0.5) ? "1" : "2"});
        ASSERT_EQ(r.exitCode, 0) << where << "\n" << r.err;
        expectFiniteJson(r.out, where, true);
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_EQ(valid, 100);  // the generator mostly makes valid worlds
}
