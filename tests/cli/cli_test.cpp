// End-to-end tests of the motionlab-cli binary: run it as a user would, parse what it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "bugs/world.h"
#include "drive/drive.h"
#include "geometry/contact.h"
#include "geometry/obj_file.h"
#include "geometry/shape.h"
#include "geometry/twister.h"
#include "motion/analysis.h"
#include "motion/motion.h"
#include "motion/polyscrew.h"
#include "motion/subdivision.h"
#include "motion/timing.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"
#include "support/contact_reference.h"
#include "support/shell.h"
#include "support/test_support.h"
#include "text/format.h"

using namespace motionlab;
using motionlab::test::poseDistance;
using motionlab::test::rotationAngle;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kSourceDir = MOTIONLAB_SOURCE_DIR;
const std::string kCli = MOTIONLAB_CLI_PATH;

struct RunResult {
    int exitCode = -1;
    std::string out, err;
};

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class CliTest : public ::testing::Test {
  public:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("motionlab-cli-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Runs motionlab-cli with args. input, when given, feeds its standard input through the
    // shell: a file redirected in ("<file") or a pipeline that writes into it ("cat file |").
    RunResult run(const std::vector<std::string>& args, const std::string& input = {}) {
        std::string command = test::shellQuote(kCli);
        for (const std::string& a : args)
            command.append(" ").append(test::shellQuote(a));
        const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
        command.append(" >")
            .append(test::shellQuote(out.string()))
            .append(" 2>")
            .append(test::shellQuote(err.string()));
        if (!input.empty())
            command = input.ends_with('|') ? input + " " + command : command + " " + input;
        const int status = std::system(command.c_str());
        RunResult r;
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = readFile(out);
        r.err = readFile(err);
        return r;
    }

    fs::path writePreset(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p;
    }

    static std::string preset(const std::string& name) {
        return (kSourceDir / "presets" / name).string();
    }
    const fs::path& dir() const { return dir_; }

  protected:
    fs::path dir_;
};

MotionSpec specOf(const std::string& file) {
    const PresetLoadResult r = loadPreset(file);
    EXPECT_TRUE(r.ok()) << file;
    return r.ok() ? r.preset->motion : MotionSpec{};
}

// The baked motion of a preset, as the CLI builds it, with settings replacing the preset's
// subdivision settings when given (the effect of --scheme, --levels and --s).
Motion motionOf(const std::string& file, std::optional<SubdivisionSettings> settings = {}) {
    MotionSpec spec = specOf(file);
    if (settings) spec.subdivision = *settings;
    Motion motion;
    motion.update(spec);
    return motion;
}

Vec3 vec3(const json& j) {
    return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// [x, y, z, w] as printed, to GLM's Quat(w, x, y, z).
Quat quat(const json& j) {
    return Quat(j[3].get<double>(), j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// q equals expected or -expected, bit for bit.
bool sameRotation(const Quat& q, const Quat& expected) {
    return q == expected || q == -expected;
}

// Asserts that the printed samples are the motion's poses at their u, bit for bit.
void expectSamplesOf(const json& samples, const Motion& motion) {
    for (const json& sample : samples) {
        const Pose expected = motion.evaluate(sample.at("u").get<double>());
        EXPECT_EQ(vec3(sample.at("position")), expected.O);
        EXPECT_TRUE(sameRotation(quat(sample.at("rotation")), expected.rotation()));
    }
}

}  // namespace

TEST_F(CliTest, EvalPrintsTheMotionExactly) {
    const std::string file = preset("default.json");
    const RunResult r = run({"eval", file});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json doc = json::parse(r.out);
    const json& samples = doc.at("samples");
    ASSERT_EQ(samples.size(), 101u);
    const Motion motion = motionOf(file);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double u = samples[i].at("u").get<double>();
        EXPECT_EQ(u, static_cast<double>(i) / 100.0);
        const Pose expected = motion.evaluate(u);
        // Shortest round-trip output: the printed doubles are the computed ones, bit for bit.
        EXPECT_EQ(vec3(samples[i].at("position")), expected.O);
        const json& q = samples[i].at("rotation");
        const Pose fromQ = Pose::fromPositionRotation(
            Vec3(0),
            Quat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>()));
        EXPECT_LT(poseDistance(fromQ, Pose{Vec3(0), expected.I, expected.J, expected.K}), 1e-15);
    }
    // Consecutive quaternions stay on one hemisphere.
    for (std::size_t i = 1; i < samples.size(); ++i) {
        double dot = 0;
        for (int c = 0; c < 4; ++c)
            dot += samples[i]["rotation"][c].get<double>() *
                   samples[i - 1]["rotation"][c].get<double>();
        EXPECT_GT(dot, 0.0);
    }
}

TEST_F(CliTest, EvalStartsAndEndsAtTheKeyPoses) {
    const std::string file = preset("flying-path.json");
    const RunResult r = run({"eval", file, "--samples", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json samples = json::parse(r.out).at("samples");
    ASSERT_EQ(samples.size(), 3u);
    const json presetJson = json::parse(readFile(file));
    const json& keys = presetJson["motion"]["keyposes"];
    EXPECT_LT(glm::length(vec3(samples[0]["position"]) - vec3(keys[0]["position"])), 1e-15);
    if (!presetJson["motion"].value("closed", false)) {
        EXPECT_LT(
            glm::length(vec3(samples[2]["position"]) - vec3(keys[keys.size() - 1]["position"])),
            1e-12);
    }
}

TEST_F(CliTest, EvalWithoutTimesPrintsTodaysOutputByteForByte) {
    // The output README.md shows, from before key times existed.
    const RunResult r = run({"eval", preset("two-poses.json"), "--samples", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out,
              "{\"samples\":[\n"
              "{\"u\":0,\"position\":[-2.5,0,0],\"rotation\":[0,0,0,1]},\n"
              "{\"u\":0.5,\"position\":[0.4009734648356482,0.23967013566372075,0.7393725276738217],"
              "\"rotation\":[0.24247072825491253,0.48494145650982506,0.12123536412745622,"
              "0.8314696123025452]},\n"
              "{\"u\":1,\"position\":[2.5,1.5,-1],\"rotation\":[0.40321408483365584,"
              "0.8064281696673117,0.2016070424168279,0.38268343236508984]}\n"
              "]}\n");
    const RunResult csv = run({"eval", preset("two-poses.json"), "--samples", "2", "--format=csv"});
    EXPECT_EQ(csv.out,
              "u,px,py,pz,qx,qy,qz,qw\n0,-2.5,0,0,0,0,0,1\n1,2.5,1.5,-1,0.40321408483365584,"
              "0.8064281696673117,0.2016070424168279,0.38268343236508984\n");
}

TEST_F(CliTest, EvalAtTimesWithoutKeyTimesIsTimeOverTheDuration) {
    const std::string file = preset("screwbender.json");
    const json bySamples = json::parse(run({"eval", file, "--samples", "5"}).out).at("samples");
    const RunResult r = run({"eval", file, "--times", "0,1,2,3,4"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json byTimes = json::parse(r.out).at("samples");
    ASSERT_EQ(byTimes.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(byTimes[i].at("time").get<double>(), static_cast<double>(i));
        EXPECT_EQ(byTimes[i].at("u"), bySamples[i].at("u"));
        EXPECT_EQ(byTimes[i].at("position"), bySamples[i].at("position"));
        EXPECT_EQ(byTimes[i].at("rotation"), bySamples[i].at("rotation"));
    }
    const json slow =
        json::parse(run({"eval", file, "--times", "4", "--duration", "8"}).out).at("samples");
    EXPECT_EQ(slow[0].at("u").get<double>(), 0.5);
    const RunResult csv = run({"eval", file, "--times", "2", "--format", "csv"});
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')), "time,u,px,py,pz,qx,qy,qz,qw");
    EXPECT_EQ(csv.out.substr(csv.out.find('\n') + 1, 6), "2,0.5,");
}

TEST_F(CliTest, EvalAtTimesFollowsTheKeyPosesTimes) {
    const fs::path file = writePreset("timed.json", R"({"format":"motionlab-preset","version":1,
        "motion":{"keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1],"time":0.5},
                              {"position":[1,0,0],"rotation":[0,0,0,1],"time":1},
                              {"position":[1,2,0],"rotation":[0,0,0,1],"time":4}]}})");
    const RunResult r = run({"eval", file.string(), "--times", "0,0.5,1,2.5,4,9"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json samples = json::parse(r.out).at("samples");
    ASSERT_EQ(samples.size(), 6u);
    // Held at key 0 before its time, the keys at their times, held at the end after it.
    const std::vector<double> expectedU = {0.0, 0.0, 0.5, -1.0, 1.0, 1.0};
    TimingMap map;
    map.assign(specOf(file.string()), 4.0);
    const Motion motion = motionOf(file.string());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double t = samples[i].at("time").get<double>();
        const double u = samples[i].at("u").get<double>();
        EXPECT_EQ(u, map.parameter(t));
        if (expectedU[i] >= 0.0) {
            EXPECT_EQ(u, expectedU[i]) << t;
        }
    }
    EXPECT_GT(samples[3].at("u").get<double>(), 0.5);
    EXPECT_LT(samples[3].at("u").get<double>(), 1.0);
    expectSamplesOf(samples, motion);
    EXPECT_EQ(vec3(samples[2].at("position")), Vec3(1, 0, 0));
    // --duration matters only without key times, and says so.
    const RunResult ignored = run({"eval", file.string(), "--times", "1", "--duration", "9"});
    EXPECT_EQ(ignored.exitCode, 0);
    EXPECT_NE(ignored.err.find("--duration is ignored"), std::string::npos) << ignored.err;
}

TEST_F(CliTest, EvalCsvHasAHeaderAndTheSameNumbers) {
    const std::string file = preset("two-poses.json");
    const RunResult csv = run({"eval", file, "--samples=7", "--format", "csv"});
    const RunResult js = run({"eval", file, "--samples", "7"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    std::istringstream lines(csv.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "u,px,py,pz,qx,qy,qz,qw");
    const json samples = json::parse(js.out).at("samples");
    int row = 0;
    while (std::getline(lines, line)) {
        std::vector<double> values;
        std::istringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ','))
            values.push_back(std::strtod(cell.c_str(), nullptr));
        ASSERT_EQ(values.size(), 8u);
        const json& s = samples[static_cast<std::size_t>(row)];
        EXPECT_EQ(values[0], s["u"].get<double>());
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(values[1 + c], s["position"][c].get<double>());
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(values[4 + c], s["rotation"][c].get<double>());
        ++row;
    }
    EXPECT_EQ(row, 7);
}

TEST_F(CliTest, ScrewsListsOneScrewPerSegment) {
    const std::string file = preset("flying-path.json");
    const RunResult r = run({"screws", file});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json segments = json::parse(r.out).at("segments");
    const Motion baked = motionOf(file);
    const Polyscrew& motion = baked.path();
    ASSERT_EQ(segments.size(), static_cast<std::size_t>(motion.segmentCount()));
    for (int k = 0; k < motion.segmentCount(); ++k) {
        const json& s = segments[static_cast<std::size_t>(k)];
        const Screw& expected = motion.screw(k);
        EXPECT_EQ(s["angle"].get<double>(), expected.angle);
        EXPECT_EQ(s["distance"].get<double>(), expected.distance);
        EXPECT_EQ(vec3(s["axis_point"]), expected.axisPoint);
        EXPECT_EQ(vec3(s["axis_direction"]), expected.axisDirection);
        EXPECT_GT(expected.angle, 0.0);  // the flying path turns on every segment
    }
}

TEST_F(CliTest, ValidateAcceptsEveryShippedPreset) {
    for (const auto& entry : fs::directory_iterator(kSourceDir / "presets")) {
        if (entry.path().extension() != ".json") continue;
        const RunResult r = run({"validate", entry.path().string()});
        EXPECT_EQ(r.exitCode, 0) << entry.path() << ": " << r.err;
        EXPECT_EQ(r.err, "") << entry.path();
        EXPECT_NE(r.out.find("valid"), std::string::npos);
    }
}

TEST_F(CliTest, ValidateRejectsABrokenPresetNamingFileAndField) {
    const fs::path bad =
        writePreset("bad.json", R"({"format":"motionlab-preset","version":1,"motion":{
        "keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[1,"x",0],"rotation":[0,0,0,1]}]}})");
    const RunResult r = run({"validate", bad.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("motion.keyposes[1].position"), std::string::npos) << r.err;
    // eval and screws refuse it the same way, printing nothing on stdout.
    for (const char* command : {"eval", "screws"}) {
        const RunResult e = run({command, bad.string()});
        EXPECT_EQ(e.exitCode, 2);
        EXPECT_EQ(e.out, "");
        EXPECT_NE(e.err.find("motion.keyposes[1].position"), std::string::npos);
    }
}

TEST_F(CliTest, MissingFileIsAnErrorThatNamesIt) {
    const std::string missing = (dir_ / "nope.json").string();
    const RunResult r = run({"eval", missing});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
}

TEST_F(CliTest, WarningsGoToStderrAndTheCommandStillRuns) {
    const fs::path odd =
        writePreset("odd.json", R"({"format":"motionlab-preset","version":1,"colour":"red",
        "motion":{"keyposes":[{"position":[0,0,0],"rotation":[0,0,0,2]},{"position":[1,0,0],"rotation":[0,0,0,1]}]}})");
    const RunResult r = run({"eval", odd.string(), "--samples", "2"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos);
    EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("motion.keyposes[0].rotation"), std::string::npos) << r.err;
    EXPECT_EQ(json::parse(r.out)["samples"].size(), 2u);
}

TEST_F(CliTest, BadArgumentsExitWithTwoAndPrintNothingOnStdout) {
    const std::string file = preset("default.json");
    const std::vector<std::vector<std::string>> calls = {
        {},
        {"frobnicate", file},
        {"eval"},
        {"eval", file, "extra.json"},
        {"eval", file, "--samples", "0"},
        {"eval", file, "--samples", "12abc"},
        {"eval", file, "--samples", "-5"},
        {"eval", file, "--samples"},
        {"eval", file, "--format", "xml"},
        {"eval", file, "--colour", "red"},
        {"eval", file, "--times", ""},
        {"eval", file, "--times", "1,,2"},
        {"eval", file, "--times", "-1"},
        {"eval", file, "--times", "1,2", "--samples", "3"},
        {"eval", file, "--duration", "3"},
        {"eval", file, "--times", "1", "--duration", "0"},
        {"screws", file, "--samples", "3"},
        {"validate", "-x"},
        {"refine"},
        {"refine", file, "--samples", "3"},
        {"analyze", file, "--format", "csv"},
        {"validate", file, "--scheme", "bspline"},
    };
    for (const auto& call : calls) {
        const RunResult r = run(call);
        std::string joined;
        for (const auto& a : call)
            joined += a + " ";
        EXPECT_EQ(r.exitCode, 2) << joined;
        EXPECT_EQ(r.out, "") << joined;
        EXPECT_NE(r.err, "") << joined;
    }
}

TEST_F(CliTest, HelpIsAvailableForTheToolAndEveryCommand) {
    const RunResult top = run({"--help"});
    EXPECT_EQ(top.exitCode, 0);
    for (const char* name :
         {"eval", "screws", "refine", "analyze", "validate", "contact", "sweep"}) {
        EXPECT_NE(top.out.find(name), std::string::npos);
        const RunResult r = run({name, "--help"});
        EXPECT_EQ(r.exitCode, 0) << name;
        EXPECT_NE(r.out.find(std::string("usage: motionlab-cli ") + name), std::string::npos)
            << r.out;
    }
    EXPECT_NE(run({"eval", "--help"}).out.find("--samples"), std::string::npos);
    for (const char* name : {"eval", "refine", "analyze", "contact", "sweep"}) {
        const std::string help = run({name, "--help"}).out;
        for (const char* option : {"--scheme NAME", "--levels N", "--s X"})
            EXPECT_NE(help.find(option), std::string::npos) << name << ": " << option;
    }
    EXPECT_NE(run({"screws", "--help"}).out.find("[--refined]"), std::string::npos);
}

// [SECTION] Subdivision: eval, screws, refine, analyze

namespace {

std::size_t count(const MotionSpec& spec) {
    return refinedPoseCount(spec.keyPoses.size(), spec.closed, spec.subdivision);
}

}  // namespace

TEST_F(CliTest, EvalSamplesTheSubdividedMotionOfThePreset) {
    const std::string file = preset("flying-loop.json");  // bspline, 4 levels
    const RunResult r = run({"eval", file, "--samples", "33"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json samples = json::parse(r.out).at("samples");
    ASSERT_EQ(samples.size(), 33u);
    const Motion smooth = motionOf(file);
    ASSERT_EQ(smooth.settings().scheme, Scheme::BSpline);
    expectSamplesOf(samples, smooth);
    // Not the polyscrew of the key poses: the B-spline cuts the corners.
    const Motion plain = motionOf(file, SubdivisionSettings{Scheme::Polyscrew, 4, 0.5});
    double farthest = 0.0;
    for (const json& sample : samples) {
        const Vec3 p = plain.evaluate(sample["u"].get<double>()).O;
        farthest = std::max(farthest, glm::length(vec3(sample["position"]) - p));
    }
    EXPECT_GT(farthest, 0.1);
}

TEST_F(CliTest, EvalOverridesSchemeLevelsAndS) {
    const std::string file = preset("screwbender.json");  // jarek, 4 levels
    const RunResult r =
        run({"eval", file, "--samples", "21", "--scheme", "jspline", "--levels", "3", "--s=1.5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json samples = json::parse(r.out).at("samples");
    ASSERT_EQ(samples.size(), 21u);
    expectSamplesOf(samples, motionOf(file, SubdivisionSettings{Scheme::JSpline, 3, 1.5}));

    // --levels alone keeps the preset's scheme; --levels 0 is the polyscrew of the key poses.
    const RunResult zero = run({"eval", file, "--samples", "11", "--levels", "0"});
    ASSERT_EQ(zero.exitCode, 0) << zero.err;
    const json plain = json::parse(zero.out).at("samples");
    expectSamplesOf(plain, motionOf(file, SubdivisionSettings{Scheme::Polyscrew, 4, 0.5}));
    expectSamplesOf(plain, motionOf(file, SubdivisionSettings{Scheme::Jarek, 0, 0.5}));

    // A negative s is a value, not an option.
    const RunResult negative =
        run({"eval", file, "--samples", "5", "--scheme", "jspline", "--s", "-1.5"});
    ASSERT_EQ(negative.exitCode, 0) << negative.err;
    expectSamplesOf(json::parse(negative.out).at("samples"),
                    motionOf(file, SubdivisionSettings{Scheme::JSpline, 4, -1.5}));
}

TEST_F(CliTest, SWithoutJSplineIsAWarningAndChangesNothing) {
    const std::string file = preset("screwbender.json");
    const RunResult with = run({"eval", file, "--samples", "9", "--s", "2"});
    const RunResult without = run({"eval", file, "--samples", "9"});
    ASSERT_EQ(with.exitCode, 0) << with.err;
    EXPECT_EQ(with.err, "warning: --s is used only by the scheme jspline; jarek ignores it\n");
    EXPECT_EQ(with.out, without.out);
}

TEST_F(CliTest, APresetsKeptSIsUsedWhenTheSchemeIsSwitchedToJSpline) {
    const fs::path kept = writePreset("kept.json", R"({"format":"motionlab-preset","version":1,
        "motion":{"keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},
                              {"position":[2,1,0],"rotation":[0,0.6,0,0.8]},
                              {"position":[4,0,1],"rotation":[0.6,0,0,0.8]}],
                  "scheme":"bspline","levels":2,"s":1.5}})");
    const RunResult r = run({"analyze", kept.string(), "--scheme", "jspline", "--samples", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The preset's warning, then the figures of J_1.5.
    EXPECT_NE(r.err.find("motion.s: used only by the scheme \"jspline\""), std::string::npos)
        << r.err;
    const json doc = json::parse(r.out);
    EXPECT_EQ(doc["scheme"], "jspline");
    EXPECT_EQ(doc["s"].get<double>(), 1.5);
    EXPECT_EQ(doc["levels"].get<int>(), 2);
}

TEST_F(CliTest, ScrewsPrintsTheKeyPoseScrewsUnlessAskedForTheRefinedOnes) {
    const std::string file = preset("screwbender.json");  // jarek, 4 levels, 6 key poses
    const RunResult keys = run({"screws", file});
    ASSERT_EQ(keys.exitCode, 0) << keys.err;
    const json keySegments = json::parse(keys.out).at("segments");
    const MotionSpec spec = specOf(file);
    ASSERT_EQ(keySegments.size(), spec.keyPoses.size() - 1);
    const Polyscrew keyPolyscrew(toPoses(spec.keyPoses), spec.closed, spec.interpolation);
    for (int k = 0; k < keyPolyscrew.segmentCount(); ++k) {
        const json& s = keySegments[static_cast<std::size_t>(k)];
        EXPECT_EQ(s["angle"].get<double>(), keyPolyscrew.screw(k).angle);
        EXPECT_EQ(vec3(s["axis_point"]), keyPolyscrew.screw(k).axisPoint);
    }

    const RunResult refined = run({"screws", file, "--refined", "--levels", "2"});
    ASSERT_EQ(refined.exitCode, 0) << refined.err;
    const json segments = json::parse(refined.out).at("segments");
    const Motion motion = motionOf(file, SubdivisionSettings{Scheme::Jarek, 2, 0.5});
    ASSERT_EQ(segments.size(), static_cast<std::size_t>(motion.path().segmentCount()));
    EXPECT_EQ(segments.size(), 5u * 4u);
    for (int k = 0; k < motion.path().segmentCount(); ++k) {
        const json& s = segments[static_cast<std::size_t>(k)];
        const Screw& expected = motion.path().screw(k);
        EXPECT_EQ(s["from"].get<int>(), k);
        EXPECT_EQ(s["to"].get<int>(), k + 1);
        EXPECT_EQ(s["angle"].get<double>(), expected.angle);
        EXPECT_EQ(s["distance"].get<double>(), expected.distance);
        EXPECT_EQ(vec3(s["axis_direction"]), expected.axisDirection);
    }
}

TEST_F(CliTest, RefinePrintsTheRefinedPosesExactly) {
    const std::string file = preset("screwbender.json");  // open, jarek, 4 levels
    const RunResult r = run({"refine", file});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json poses = json::parse(r.out).at("poses");
    const MotionSpec spec = specOf(file);
    const Motion motion = motionOf(file);
    const std::vector<Pose>& expected = motion.refinedPoses();
    ASSERT_EQ(poses.size(), count(spec));
    ASSERT_EQ(poses.size(), (spec.keyPoses.size() - 1) * 16 + 1);
    ASSERT_EQ(poses.size(), expected.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        EXPECT_EQ(vec3(poses[i].at("position")), expected[i].O) << i;
        EXPECT_TRUE(sameRotation(quat(poses[i].at("rotation")), expected[i].rotation())) << i;
        if (i > 0) {
            EXPECT_GT(glm::dot(quat(poses[i]["rotation"]), quat(poses[i - 1]["rotation"])), 0.0);
        }
    }
    // An open motion starts and ends at its key poses.
    const KeyPose& first = spec.keyPoses.front();
    const KeyPose& last = spec.keyPoses.back();
    EXPECT_EQ(vec3(poses.front()["position"]), first.position);
    EXPECT_EQ(vec3(poses.back()["position"]), last.position);
    EXPECT_LT(rotationAngle(quat(poses.front()["rotation"]) * glm::conjugate(first.rotation)),
              1e-14);
    EXPECT_LT(rotationAngle(quat(poses.back()["rotation"]) * glm::conjugate(last.rotation)), 1e-14);
}

TEST_F(CliTest, RefineWithFourPointKeepsTheKeyPosesAtEveryTwoToTheLevels) {
    const std::string file = preset("screwbender.json");
    const RunResult r = run({"refine", file, "--scheme", "fourpoint", "--levels", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json poses = json::parse(r.out).at("poses");
    const MotionSpec spec = specOf(file);
    ASSERT_EQ(poses.size(), (spec.keyPoses.size() - 1) * 8 + 1);
    for (std::size_t j = 0; j < spec.keyPoses.size(); ++j) {
        const json& pose = poses[j * 8];
        const Pose key = spec.keyPoses[j].toPose();
        EXPECT_EQ(vec3(pose["position"]), key.O) << j;
        EXPECT_TRUE(sameRotation(quat(pose["rotation"]), key.rotation())) << j;
    }
    // The B-spline, approximating, moves the inner key poses.
    const RunResult bspline = run({"refine", file, "--scheme", "bspline", "--levels", "3"});
    ASSERT_EQ(bspline.exitCode, 0) << bspline.err;
    const json moved = json::parse(bspline.out).at("poses");
    ASSERT_EQ(moved.size(), poses.size());
    EXPECT_GT(glm::length(vec3(moved[8]["position"]) - spec.keyPoses[1].position), 0.05);
}

TEST_F(CliTest, RefineOfAClosedLoopHasTwoToTheLevelsPosesPerKeyPose) {
    const std::string file = preset("flying-loop.json");  // closed, bspline, 4 levels
    const MotionSpec spec = specOf(file);
    for (const char* levels : {"0", "1", "4", "8"}) {
        const RunResult r = run({"refine", file, "--levels", levels});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const json poses = json::parse(r.out).at("poses");
        const Motion motion =
            motionOf(file, SubdivisionSettings{Scheme::BSpline, std::atoi(levels), 0.5});
        EXPECT_EQ(poses.size(), spec.keyPoses.size() << std::atoi(levels)) << levels;
        ASSERT_EQ(poses.size(), motion.refinedPoses().size());
        const std::size_t last = poses.size() - 1;
        EXPECT_EQ(vec3(poses[last]["position"]), motion.refinedPoses()[last].O);
    }
    // polyscrew: the key poses themselves.
    const RunResult plain = run({"refine", file, "--scheme", "polyscrew"});
    const json poses = json::parse(plain.out).at("poses");
    ASSERT_EQ(poses.size(), spec.keyPoses.size());
    for (std::size_t j = 0; j < poses.size(); ++j)
        EXPECT_EQ(vec3(poses[j]["position"]), spec.keyPoses[j].position);
}

TEST_F(CliTest, AnalyzePrintsTheFiguresOfTheBakedMotion) {
    const std::string file = preset("flying-loop.json");
    const RunResult r = run({"analyze", file});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json doc = json::parse(r.out);
    const Motion motion = motionOf(file);
    const MotionAnalysis a = analyzeMotion(motion.path());
    EXPECT_EQ(doc.at("scheme"), "bspline");
    EXPECT_EQ(doc.at("levels").get<int>(), 4);
    EXPECT_EQ(doc.at("s").get<double>(), 1.0);
    EXPECT_EQ(doc.at("interpolation"), "screw");
    EXPECT_EQ(doc.at("closed").get<bool>(), true);
    EXPECT_EQ(doc.at("key_poses").get<std::size_t>(), motion.keyPoses().size());
    EXPECT_EQ(doc.at("refined_poses").get<std::size_t>(), motion.refinedPoses().size());
    EXPECT_EQ(doc.at("refined_poses").get<std::size_t>(), 8u * 16u);
    EXPECT_EQ(doc.at("segments").get<int>(), a.segments);
    const std::pair<const char*, double> figures[] = {
        {"path_length", a.pathLength},
        {"total_rotation", a.totalRotation},
        {"max_speed", a.maxSpeed},
        {"max_angular_speed", a.maxAngularSpeed},
        {"max_linear_velocity_jump", a.maxLinearVelocityJump},
        {"max_linear_velocity_jump_u", a.maxLinearVelocityJumpU},
        {"max_angular_velocity_jump", a.maxAngularVelocityJump},
        {"max_angular_velocity_jump_u", a.maxAngularVelocityJumpU},
        {"max_linear_acceleration_jump", a.maxLinearAccelerationJump},
        {"max_linear_acceleration_jump_u", a.maxLinearAccelerationJumpU},
    };
    for (const auto& [name, value] : figures)
        EXPECT_EQ(doc.at(name).get<double>(), value) << name;  // bit for bit
    EXPECT_GT(a.pathLength, 50.0);
    EXPECT_EQ(doc.size(), 19u);  // the fields above, the counts and the speed profile: no others

    const json& profile = doc.at("speed_profile");
    ASSERT_EQ(profile.size(), 101u);
    std::vector<double> linear(101), angular(101);
    speedProfile(motion.path(), linear, angular);
    for (std::size_t i = 0; i < profile.size(); ++i) {
        EXPECT_EQ(profile[i].at("u").get<double>(), static_cast<double>(i) / 100.0);
        EXPECT_EQ(profile[i].at("linear").get<double>(), linear[i]);
        EXPECT_EQ(profile[i].at("angular").get<double>(), angular[i]);
    }
}

TEST_F(CliTest, AnalyzeSpeedProfileHasTheRequestedLength) {
    const std::string file = preset("screwbender.json");
    for (const int n : {1, 2, 7, 1000}) {
        const RunResult r = run({"analyze", file, "--samples", std::to_string(n)});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const json profile = json::parse(r.out).at("speed_profile");
        ASSERT_EQ(profile.size(), static_cast<std::size_t>(n));
        EXPECT_EQ(profile[0]["u"].get<double>(), 0.0);
        EXPECT_EQ(profile[profile.size() - 1]["u"].get<double>(), n == 1 ? 0.0 : 1.0);
    }
}

TEST_F(CliTest, AnalyzeShowsTheBSplineSmootherThanThePolyscrew) {
    const std::string file = preset("flying-loop.json");
    const RunResult smooth = run({"analyze", file, "--samples", "2"});
    const RunResult plain = run({"analyze", file, "--samples", "2", "--scheme", "polyscrew"});
    ASSERT_EQ(smooth.exitCode, 0) << smooth.err;
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const json b = json::parse(smooth.out), p = json::parse(plain.out);
    // What was applied: the polyscrew subdivides nothing.
    EXPECT_EQ(p["scheme"], "polyscrew");
    EXPECT_EQ(p["levels"].get<int>(), 0);
    EXPECT_TRUE(p["s"].is_null());
    EXPECT_EQ(p["refined_poses"], p["key_poses"]);
    for (const char* jump : {"max_linear_velocity_jump", "max_angular_velocity_jump",
                             "max_linear_acceleration_jump"}) {
        EXPECT_LT(b[jump].get<double>(), 0.2 * p[jump].get<double>()) << jump;
        EXPECT_GT(p[jump].get<double>(), 1.0) << jump;
    }
    const Motion polyscrew = motionOf(file, SubdivisionSettings{Scheme::Polyscrew, 4, 0.5});
    EXPECT_EQ(p["max_linear_velocity_jump"].get<double>(),
              analyzeMotion(polyscrew.path()).maxLinearVelocityJump);
}

TEST_F(CliTest, AnalyzeOfTheDecoupledComparisonHasNoAcceleration) {
    const std::string file = preset("compare-decoupled.json");
    const RunResult r = run({"analyze", file, "--samples", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json doc = json::parse(r.out);
    EXPECT_EQ(doc["interpolation"], "decoupled");
    EXPECT_EQ(doc["scheme"], "fourpoint");
    EXPECT_EQ(doc["s"].get<double>(), 0.0);
    // The origin moves on a straight line within each decoupled segment.
    EXPECT_EQ(doc["max_linear_acceleration_jump"].get<double>(), 0.0);
    const MotionAnalysis a = analyzeMotion(motionOf(file).path());
    EXPECT_EQ(doc["max_linear_velocity_jump"].get<double>(), a.maxLinearVelocityJump);
    EXPECT_GT(a.maxLinearVelocityJump, 0.0);
}

TEST_F(CliTest, ValidateNamesTheScheme) {
    const RunResult loop = run({"validate", preset("flying-loop.json")});
    ASSERT_EQ(loop.exitCode, 0) << loop.err;
    EXPECT_EQ(loop.out, preset("flying-loop.json") +
                            ": valid, 8 key poses, closed, screw, bspline, 4 levels\n");
    const RunResult plain = run({"validate", preset("default.json")});
    EXPECT_EQ(plain.out, preset("default.json") + ": valid, 5 key poses, open, screw, polyscrew\n");
    const fs::path jspline =
        writePreset("j.json", R"({"format":"motionlab-preset","version":1,"motion":{
        "keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[1,0,0],"rotation":[0,0,0,1]}],
        "interpolation":"decoupled","scheme":"jspline","levels":2,"s":1.5}})");
    EXPECT_EQ(
        run({"validate", jspline.string()}).out,
        jspline.string() + ": valid, 2 key poses, open, decoupled, jspline (s 1.5), 2 levels\n");
}

TEST_F(CliTest, BadSubdivisionOptionsExitWithTwoAndSayWhatIsExpected) {
    const std::string file = preset("screwbender.json");
    const std::string schemes =
        "--scheme must be one of polyscrew, fourpoint, jarek, bspline, "
        "jspline, got ";
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"eval", file, "--scheme", "four-point"}, schemes + "'four-point'"},
        {{"refine", file, "--scheme", "BSpline"}, schemes + "'BSpline'"},
        {{"analyze", file, "--scheme="}, schemes + "''"},
        {{"eval", file, "--levels", "9"}, "--levels must be a whole number from 0 to 8, got '9'"},
        {{"refine", file, "--levels", "-1"},
         "--levels must be a whole number from 0 to 8, got '-1'"},
        {{"analyze", file, "--levels", "2.5"},
         "--levels must be a whole number from 0 to 8, got '2.5'"},
        {{"eval", file, "--s", "4.5"}, "--s must be a number from -1.5 to 4, got '4.5'"},
        {{"refine", file, "--s", "-1.6"}, "--s must be a number from -1.5 to 4, got '-1.6'"},
        {{"analyze", file, "--s", "abc"}, "--s must be a number from -1.5 to 4, got 'abc'"},
        {{"eval", file, "--s", "nan"}, "--s must be a number from -1.5 to 4, got 'nan'"},
        {{"eval", file, "--s", "inf"}, "--s must be a number from -1.5 to 4, got 'inf'"},
        {{"eval", file, "--s", "1.5x"}, "--s must be a number from -1.5 to 4, got '1.5x'"},
        {{"eval", file, "--s"}, "option --s needs a value"},
        {{"analyze", file, "--samples", "0"},
         "--samples must be a whole number from 1 to 1000000, got '0'"},
        {{"analyze", file, "--samples", "1000001"},
         "--samples must be a whole number from 1 to 1000000, got '1000001'"},
        {{"screws", file, "--scheme", "bspline"}, "apply only with --refined"},
        {{"screws", file, "--refined=yes"}, "option --refined takes no value"},
        {{"eval", file, "--refined"}, "unknown option --refined for 'eval'"},
    };
    for (const Case& c : cases) {
        const RunResult r = run(c.args);
        SCOPED_TRACE(c.message);
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        // The command's usage follows, so the valid options are in view.
        EXPECT_NE(r.err.find("usage: motionlab-cli " + c.args[0]), std::string::npos) << r.err;
    }
}

TEST_F(CliTest, RefineAndAnalyzeRefuseABrokenPreset) {
    const fs::path bad =
        writePreset("bad.json", R"({"format":"motionlab-preset","version":1,"motion":{
        "keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[1,0,0],"rotation":[0,0,0,1]}],
        "scheme":"jspline","s":7}})");
    for (const char* command : {"refine", "analyze", "eval", "screws", "validate"}) {
        const RunResult r = run({command, bad.string()});
        EXPECT_EQ(r.exitCode, 2) << command;
        EXPECT_EQ(r.out, "") << command;
        EXPECT_NE(r.err.find(bad.string() + ": motion.s: expected a number from -1.5 to 4"),
                  std::string::npos)
            << r.err;
    }
}

// [SECTION] simulate

namespace {

// The JSON Lines of simulate's output, each parsed.
std::vector<json> jsonLines(const std::string& text) {
    std::vector<json> lines;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        lines.push_back(json::parse(line));
    return lines;
}

std::string hexHash(std::uint64_t h) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

BugWorldSpec bugSpecOf(const std::string& file) {
    const PresetLoadResult r = loadPreset(file);
    EXPECT_TRUE(r.ok() && r.preset->bugs) << file;
    return r.ok() && r.preset->bugs ? *r.preset->bugs : BugWorldSpec{};
}

}  // namespace

TEST_F(CliTest, SimulatePrintsTheStatesEveryKStepsAndASummaryExactly) {
    const std::string file = preset("sumo-ring.json");
    const RunResult r = run({"simulate", file, "--steps", "20", "--every", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const std::vector<json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 6u);  // steps 0, 5, 10, 15, 20, then the summary
    // The same world stepped in-process: every printed number is the double itself.
    const BugWorldSpec spec = bugSpecOf(file);
    BugWorld world = makeWorld(spec);
    for (int k = 0; k <= 20; ++k) {
        if (k % 5 == 0) {
            const json& line = lines[static_cast<std::size_t>(k / 5)];
            EXPECT_EQ(line.at("step").get<int>(), k);
            const json& bugs = line.at("bugs");
            ASSERT_EQ(bugs.size(), world.bugCount());
            for (std::size_t i = 0; i < world.bugCount(); ++i) {
                const json& b = bugs[i];
                const BugBody& body = world.bodies[i];
                EXPECT_EQ(b.at("id").get<std::size_t>(), i);
                EXPECT_EQ(b.at("x").get<double>(), body.x);
                EXPECT_EQ(b.at("y").get<double>(), body.y);
                EXPECT_EQ(b.at("heading").get<double>(), body.heading);
                EXPECT_EQ(b.at("vx").get<double>(), body.vx);
                EXPECT_EQ(b.at("vy").get<double>(), body.vy);
                EXPECT_EQ(b.at("omega").get<double>(), body.omega);
                EXPECT_EQ(b.at("out").get<bool>(), world.outStep[i] >= 0);
                const json& feet = b.at("feet");
                ASSERT_EQ(feet.size(), 6u);
                for (std::size_t f = 0; f < 6; ++f) {
                    const Foot& foot = world.feet[i * 6 + f];
                    EXPECT_EQ(feet[f].at("x").get<double>(), foot.x);
                    EXPECT_EQ(feet[f].at("y").get<double>(), foot.y);
                    EXPECT_EQ(feet[f].at("z").get<double>(), foot.z);
                    EXPECT_EQ(feet[f].at("down").get<bool>(), foot.state == FootState::ToeDown);
                }
            }
        }
        if (k < 20) {
            ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
        }
    }
    const json& summary = lines.back().at("summary");
    EXPECT_EQ(summary.at("steps").get<int>(), 20);
    EXPECT_EQ(summary.at("state_hash").get<std::string>(), hexHash(stateHash(world)));
    EXPECT_TRUE(summary.at("out").is_array());
    EXPECT_TRUE(summary.contains("winner"));
}

TEST_F(CliTest, SimulateEveryZeroPrintsOnlyTheSummaryWithTheMatchResult) {
    const RunResult r =
        run({"simulate", preset("sumo-ring.json"), "--steps", "300", "--every", "0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 1u);
    const json& summary = lines[0].at("summary");
    EXPECT_EQ(summary.at("steps").get<int>(), 300);
    EXPECT_EQ(summary.at("out"), json::array({0}));  // your bug, pushed out
    EXPECT_EQ(summary.at("winner"), "sumo");
    EXPECT_EQ(summary.at("state_hash").get<std::string>().size(), 16u);
    // No match without a ring: winner is null.
    const json other =
        jsonLines(run({"simulate", preset("forest.json"), "--steps", "5", "--every", "0"}).out)[0];
    EXPECT_TRUE(other.at("summary").at("winner").is_null());
    EXPECT_EQ(other.at("summary").at("out"), json::array());
}

TEST_F(CliTest, SimulateGivesTheSameHashForOneAndTwoThreadsAndEveryRun) {
    const std::string file = preset("forest.json");
    std::vector<std::string> hashes;
    for (const char* threads : {"1", "2", "2"}) {
        const RunResult r = run({"simulate", file, "--steps", "40", "--every", "0", "--bugs", "700",
                                 "--threads", threads});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        hashes.push_back(jsonLines(r.out).at(0).at("summary").at("state_hash").get<std::string>());
    }
    EXPECT_EQ(hashes[0], hashes[1]);
    EXPECT_EQ(hashes[1], hashes[2]);
}

TEST_F(CliTest, SimulateBugsReplacesThePresetsBugsBySeededRandomOnes) {
    const std::string file = preset("forest.json");
    const RunResult r = run({"simulate", file, "--steps", "0", "--bugs", "50"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].at("bugs").size(), 50u);
    // The world randomWorldSpec makes from the preset's seed.
    const BugWorldSpec base = bugSpecOf(file);
    const BugWorld world = makeWorld(randomWorldSpec(base, 50, base.seed));
    EXPECT_EQ(lines[0].at("bugs")[17].at("x").get<double>(), world.bodies[17].x);
    EXPECT_EQ(lines[1].at("summary").at("state_hash").get<std::string>(),
              hexHash(stateHash(world)));
    EXPECT_EQ(run({"simulate", file, "--steps", "0", "--bugs", "50"}).out, r.out);
}

TEST_F(CliTest, SimulateReplaysARecordingToTheStateHashOfTheWorldItWasRecordedIn) {
    // A user steering sumo-ring's bug (by the raw spring) for 300 steps, in-process: a target
    // circling the ring's centre, none while the button is up (steps 100 to 139).
    BugWorldSpec spec = bugSpecOf(preset("sumo-ring.json"));
    spec.bugs[0].steering = SteeringMode::Spring;
    BugWorld world = makeWorld(spec);
    BugRecording recording;
    for (int k = 0; k < 300; ++k) {
        std::optional<Vec2> target;
        if (k < 100 || k >= 140) target = Vec2(4.0 * std::cos(0.05 * k), 4.0 * std::sin(0.05 * k));
        recording.targets.push_back(target);
        setTarget(world, 0, target);
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
    }
    spec.recording = recording;
    Preset file;
    file.name = "recorded";
    file.bugs = spec;
    const fs::path path = dir_ / "recorded.json";
    ASSERT_FALSE(savePreset(path, file).has_value());
    const RunResult r = run({"simulate", path.string(), "--steps", "300", "--every", "0"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json summary = jsonLines(r.out).at(0).at("summary");
    EXPECT_EQ(summary.at("state_hash").get<std::string>(), hexHash(stateHash(world)));
    // The recording is what made the difference: without it the world is another.
    spec.recording.reset();
    BugWorld unsteered = makeWorld(spec);
    for (int k = 0; k < 300; ++k)
        ASSERT_FALSE(stepWorld(unsteered, spec.params()).has_value());
    EXPECT_NE(hexHash(stateHash(unsteered)), hexHash(stateHash(world)));
}

TEST_F(CliTest, SimulateWalksThePathsAsTheDriveDoes) {
    BugWorldSpec spec = bugSpecOf(preset("forest.json"));
    BugSpec& walker = spec.bugs[0];
    walker.waypoints.clear();
    walker.path = BugPath{{PathKeyPose{Vec2(-6, -6), 0.0}, PathKeyPose{Vec2(6, -6), 0.8},
                           PathKeyPose{Vec2(6, 6), 2.4}, PathKeyPose{Vec2(-6, 6), -2.4}},
                          true,
                          0.15};
    ASSERT_FALSE(validate(spec).has_value());
    Preset file;
    file.bugs = spec;
    const fs::path path = dir_ / "path.json";
    ASSERT_FALSE(savePreset(path, file).has_value());
    const RunResult r = run({"simulate", path.string(), "--steps", "400", "--every", "100"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 6u);
    const Drive drive = makeDrive(spec);
    BugWorld world = makeWorld(spec);
    for (int k = 0; k < 400; ++k) {
        applyDrive(drive, world, spec.dt);
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
    }
    EXPECT_EQ(lines[4].at("bugs")[0].at("x").get<double>(), world.bodies[0].x);
    EXPECT_EQ(lines[5].at("summary").at("state_hash").get<std::string>(),
              hexHash(stateHash(world)));
}

TEST_F(CliTest, SimulateBugsDropsTheRecordingWithAWarning) {
    BugWorldSpec spec = bugSpecOf(preset("sumo-ring.json"));
    spec.recording = BugRecording{0, {Vec2(3, 3), Vec2(3, 4)}};
    Preset file;
    file.bugs = spec;
    const fs::path path = dir_ / "recorded.json";
    ASSERT_FALSE(savePreset(path, file).has_value());
    const RunResult r =
        run({"simulate", path.string(), "--steps", "3", "--every", "0", "--bugs", "40"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err,
              "warning: --bugs: the preset's recording (of bug 0) is not replayed: the bugs are "
              "replaced by random ones\n");
    BugWorld world = makeWorld(randomWorldSpec(spec, 40, spec.seed));
    for (int k = 0; k < 3; ++k)
        ASSERT_FALSE(stepWorld(world, spec.params()).has_value());
    EXPECT_EQ(jsonLines(r.out).at(0).at("summary").at("state_hash").get<std::string>(),
              hexHash(stateHash(world)));
}

TEST_F(CliTest, SimulateRefusesBadArgumentsAndPresetsWithoutBugs) {
    const std::string bugs = preset("sumo-ring.json");
    const std::vector<std::vector<std::string>> calls = {
        {"simulate", bugs},
        {"simulate", bugs, "--steps"},
        {"simulate", bugs, "--steps", "-1"},
        {"simulate", bugs, "--steps", "ten"},
        {"simulate", bugs, "--steps", "5", "--every", "-2"},
        {"simulate", bugs, "--steps", "5", "--threads", "0"},
        {"simulate", bugs, "--steps", "5", "--threads", "65"},
        {"simulate", bugs, "--steps", "5", "--bugs", "-3"},
        {"simulate", bugs, "--steps", "5", "--bugs", "100000000"},
        {"simulate", bugs, "--steps", "5", "--samples", "3"},
        {"simulate", "--steps", "5"},
        {"simulate", preset("two-poses.json"), "--steps", "5"},
        {"simulate", (dir_ / "missing.json").string(), "--steps", "5"},
        {"eval", bugs},
        {"refine", bugs},
    };
    for (const auto& call : calls) {
        std::string joined;
        for (const auto& a : call)
            joined += a + " ";
        const RunResult r = run(call);
        EXPECT_EQ(r.exitCode, 2) << joined;
        EXPECT_EQ(r.out, "") << joined;
        EXPECT_NE(r.err, "") << joined;
    }
    EXPECT_NE(run({"simulate", bugs}).err.find("--steps N is required"), std::string::npos);
    EXPECT_NE(
        run({"simulate", preset("two-poses.json"), "--steps", "1"}).err.find("has no bugs section"),
        std::string::npos);
    EXPECT_NE(run({"eval", bugs}).err.find("has no motion section"), std::string::npos);
}

TEST_F(CliTest, SimulateHasHelpAndValidateDescribesBugWorlds) {
    const RunResult help = run({"simulate", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    for (const char* part : {"usage: motionlab-cli simulate PRESET", "--steps N", "--every K",
                             "--threads T", "--bugs N", "state_hash",
                             "Paths and a\nrecording are replayed", "a recording is dropped"})
        EXPECT_NE(help.out.find(part), std::string::npos) << part;
    EXPECT_NE(run({"--help"}).out.find("simulate"), std::string::npos);
    const RunResult v = run({"validate", preset("sumo-brawl.json")});
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(
        v.out.find("valid, no motion, 5 bugs (1 controlled, 4 sumo), a ring of radius 16, 0 trees"),
        std::string::npos)
        << v.out;
}

TEST_F(CliTest, ACommandThatWouldBuildMoreThanTheLimitsRefusesBeforeBuildingAndSaysWhatLowersIt) {
    // The issue's reproducer, scaled: 8,193 identical open key poses at 8 levels ask for
    // 2,097,153 refined poses, one more than kMaxRefinedPoses.
    Preset many;
    many.motion.keyPoses.assign(8'193, KeyPose{});
    many.motion.subdivision = {Scheme::Jarek, 8, 0.5};
    const fs::path file = dir_ / "many.json";
    ASSERT_FALSE(savePreset(file, many).has_value());
    const std::string expected =
        "error: " + file.string() +
        ": motion.levels: 8193 key poses (open) at 8 levels ask for 2097153 refined poses, more "
        "than the limit of 2097152 (about 1.0 GB); lower --levels to 7 or fewer\n";
    for (const std::vector<std::string>& call : std::vector<std::vector<std::string>>{
             {"refine", file.string()},
             {"eval", file.string(), "--samples", "3"},
             {"eval", file.string(), "--times", "0,1"},
             {"analyze", file.string()},
             {"export", file.string(), "--csv", (dir_ / "many.csv").string()},
             {"screws", file.string(), "--refined"},
             {"refine", file.string(), "--scheme", "bspline"}}) {
        const RunResult r = run(call);
        EXPECT_EQ(r.exitCode, 2) << call[0];
        EXPECT_EQ(r.out, "") << call[0];
        EXPECT_EQ(r.err, expected) << call[0];
    }
    // What lowers it, and what builds only the key poses.
    EXPECT_EQ(run({"eval", file.string(), "--samples", "3", "--levels", "2"}).exitCode, 0);
    EXPECT_EQ(run({"screws", file.string()}).exitCode, 0);
    EXPECT_EQ(run({"validate", file.string()}).exitCode, 0);  // a valid preset, just too large

    // --bugs above kMaxBugs: refused before the world is built (ten million took 7.9 GB).
    const RunResult bugs = run({"simulate", preset("sumo-ring.json"), "--steps", "1", "--bugs",
                                std::to_string(bug_limits::kMaxBugs + 1)});
    EXPECT_EQ(bugs.exitCode, 2);
    EXPECT_EQ(bugs.out, "");
    EXPECT_EQ(bugs.err,
              "error: --bugs 1000001 asks for more bugs than the limit of 1000000 of one world "
              "(about 0.8 GB); lower --bugs\n");
}

// [SECTION] Standard input

namespace {

// Runs motionlab-cli with its standard input fed by the shell: source is either a file
// redirected in ("<file") or a pipeline that writes into it ("cat file |").
class CliStdinTest : public CliTest {
  protected:
    RunResult runFed(const std::string& source, const std::vector<std::string>& args) {
        return run(args, source);
    }
    RunResult runWithInputFile(const fs::path& file, const std::vector<std::string>& args) {
        std::string source = "<";
        source += test::shellQuote(file.string());
        return runFed(source, args);
    }
    RunResult runWithInputPipe(const fs::path& file, const std::vector<std::string>& args) {
        std::string source = "cat ";
        source += test::shellQuote(file.string());
        source += " |";
        return runFed(source, args);
    }
};

}  // namespace

TEST_F(CliStdinTest, EveryCommandReadsThePresetFromStandardInputAsFromTheFile) {
    const std::string motion = preset("screwbender.json"), bugs = preset("sumo-ring.json");
    const std::vector<std::pair<std::string, std::vector<std::string>>> calls = {
        {motion, {"eval", "-", "--samples", "7"}},
        {motion, {"eval", "-", "--times", "0,1.5", "--format", "csv"}},
        {motion, {"screws", "-", "--refined"}},
        {motion, {"refine", "-", "--scheme", "bspline", "--levels", "2"}},
        {motion, {"analyze", "-", "--samples", "5"}},
        {bugs, {"simulate", "-", "--steps", "10", "--every", "5", "--threads", "1"}},
        {motion, {"export", "-", "--csv", (dir_ / "stdin.csv").string()}},
        {bugs, {"export", "-", "--gltf", (dir_ / "stdin.glb").string(), "--steps", "20"}},
    };
    for (const auto& [file, call] : calls) {
        std::vector<std::string> fromFile = call;
        fromFile[1] = file;
        const RunResult expected = run(fromFile);
        ASSERT_EQ(expected.exitCode, 0) << call[0] << ": " << expected.err;
        ASSERT_NE(expected.out, "") << call[0];
        for (const RunResult& r : {runWithInputFile(file, call), runWithInputPipe(file, call)}) {
            EXPECT_EQ(r.exitCode, 0) << call[0] << ": " << r.err;
            EXPECT_EQ(r.err, "") << call[0];
            EXPECT_EQ(r.out, expected.out) << call[0];
        }
    }
    // validate names what it read.
    std::string described = run({"validate", motion}).out;
    ASSERT_TRUE(described.starts_with(motion + ": valid, ")) << described;
    described.replace(0, motion.size(), "<stdin>");
    for (const RunResult& r : {runWithInputFile(motion, {"validate", "-"}),
                               runWithInputPipe(motion, {"validate", "-"})}) {
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(r.out, described);
    }
    const RunResult b = runWithInputPipe(bugs, {"validate", "-"});
    EXPECT_EQ(b.exitCode, 0) << b.err;
    EXPECT_TRUE(b.out.starts_with("<stdin>: valid, no motion, ")) << b.out;
}

TEST_F(CliStdinTest, MessagesAboutStandardInputNameItStdin) {
    const fs::path bad =
        writePreset("bad.json", R"({"format":"motionlab-preset","version":1,"motion":{
        "keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[1,"x",0],"rotation":[0,0,0,1]}]}})");
    for (const char* command : {"validate", "eval", "screws", "refine", "analyze", "simulate"}) {
        std::vector<std::string> call = {command, "-"};
        if (std::string(command) == "simulate") call = {command, "-", "--steps", "1"};
        const RunResult r = runWithInputPipe(bad, call);
        EXPECT_EQ(r.exitCode, 2) << command;
        EXPECT_EQ(r.out, "") << command;
        EXPECT_EQ(r.err,
                  "error: <stdin>: motion.keyposes[1].position[1]: expected a number, found the "
                  "string \"x\"\n")
            << command;
    }
    const fs::path odd =
        writePreset("odd.json", R"({"format":"motionlab-preset","version":1,"colour":"red",
        "motion":{"keyposes":[{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[1,0,0],"rotation":[0,0,0,1]}]}})");
    const RunResult w = runWithInputFile(odd, {"eval", "-", "--samples", "2"});
    EXPECT_EQ(w.exitCode, 0) << w.err;
    EXPECT_TRUE(w.err.starts_with("warning: <stdin>: colour: unknown field, ignored")) << w.err;
    const RunResult noBugs = runWithInputFile(odd, {"simulate", "-", "--steps", "1"});
    EXPECT_EQ(noBugs.exitCode, 2);
    EXPECT_NE(noBugs.err.find("error: <stdin>: has no bugs section; simulate needs a bug world\n"),
              std::string::npos)
        << noBugs.err;
    const RunResult noMotion = runWithInputFile(preset("sumo-ring.json"), {"eval", "-"});
    EXPECT_EQ(noMotion.exitCode, 2);
    EXPECT_NE(noMotion.err.find("error: <stdin>: has no motion section"), std::string::npos)
        << noMotion.err;
}

TEST_F(CliStdinTest, AnEmptyStandardInputIsAnError) {
    const fs::path blank = writePreset("blank.json", " \n\t\n");
    for (const RunResult& r :
         {runFed("</dev/null", {"validate", "-"}), runWithInputPipe(blank, {"eval", "-"})}) {
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err,
                  "error: <stdin>: the input is empty; expected a motionlab preset (a JSON "
                  "object)\n");
    }
}

TEST_F(CliStdinTest, AStandardInputLargerThanTheLimitIsRefusedWithTheLimit) {
    const std::string message = "error: <stdin>: is larger than 64 MiB, too large for a preset\n";
    // 64 MiB and one byte through a pipe, whose size nobody knows in advance: refused once one
    // byte past the limit has been read.
    const RunResult piped = runFed("head -c 67108865 /dev/zero |", {"validate", "-"});
    EXPECT_EQ(piped.exitCode, 2);
    EXPECT_EQ(piped.out, "");
    EXPECT_EQ(piped.err, message);
    // A file redirected to standard input is refused by its size, unread.
    const fs::path big = dir_ / "big.json";
    std::ofstream(big).close();
    fs::resize_file(big, (std::uintmax_t{64} << 20) + 1);
    const RunResult redirected = runWithInputFile(big, {"eval", "-"});
    EXPECT_EQ(redirected.exitCode, 2);
    EXPECT_EQ(redirected.out, "");
    EXPECT_EQ(redirected.err, message);
}

TEST_F(CliStdinTest, AFileNamedDashIsReadThroughAPathThatIsNotADash) {
    const fs::path dash = writePreset("-", readFile(preset("two-poses.json")));
    const RunResult r = run({"validate", (dir_ / "-").string()});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, dash.string() + ": valid, 2 key poses, open, screw, polyscrew\n");
}

// [SECTION] contact

namespace {

// A preset of key poses (a JSON array), the moving object (a shape's JSON, or empty for the
// dart) and obstacles (a JSON array, or empty for no scene section), with extra motion fields.
std::string contactPreset(const std::string& keyposes, const std::string& object,
                          const std::string& obstacles, const std::string& motionFields = "") {
    std::string text = R"({"format":"motionlab-preset","version":1,"motion":{"keyposes":)";
    text += keyposes;
    if (!object.empty()) text += R"(,"object":)" + object;
    text += motionFields + "}";
    if (!obstacles.empty()) text += R"(,"scene":{"obstacles":)" + obstacles + "}";
    return text + "}\n";
}

// A unit box from x = 0 to 2, then to 10, not turning.
const std::string kSlidingKeyPoses =
    R"([{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[2,0,0],"rotation":[0,0,0,1]},)"
    R"({"position":[10,0,0],"rotation":[0,0,0,1]}])";
const std::string kUnitBox = R"({"shape":"box","size":[1,1,1]})";

// A wall 1 thick and 4 by 4 across, its centre at x.
std::string wallAt(double x) {
    return R"({"shape":"box","size":[1,4,4],"position":[)" + json(x).dump() +
           R"(,0,0],"rotation":[0,0,0,1]})";
}

// Three key poses turning about tilted axes, through a wall across x = 3.2.
const std::string kTurningKeyPoses =
    R"([{"position":[0,0,0],"rotation":[0,0,0,1]},)"
    R"({"position":[2,0.5,0],"rotation":[0.1,0.2,0.5,0.8366600265340756]},)"
    R"({"position":[4,0,0.3],"rotation":[0.2,-0.1,0.8660254037844386,0.4472135954999579]}])";
const std::string kTurningObstacles =
    R"([{"shape":"box","size":[0.6,3,3],"position":[3.2,0,0],"rotation":[0,0,0,1]}])";
const std::string kSlab = R"({"shape":"box","size":[1,0.4,0.4]})";

// The world point's distance to the mesh's surface, the mesh placed at pose.
double surfaceDistance(const TriMesh& mesh, const Pose& pose, const Vec3& point) {
    double best = 1e300;
    for (const auto& t : mesh.triangles)
        best = std::min(
            best, test::pointTriangleDistance(point, pose.transformPoint(mesh.positions[t[0]]),
                                              pose.transformPoint(mesh.positions[t[1]]),
                                              pose.transformPoint(mesh.positions[t[2]])));
    return best;
}

// A cube of side 1 as an OBJ file.
const char* kCubeObj =
    "# a unit cube\n"
    "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n"
    "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n"
    "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
    "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";

}  // namespace

TEST_F(CliTest, ContactOfABoxSlidingIntoAWallIsTheClosedForm) {
    // The box's front face (x + 0.5) meets the wall's face at x = 4.5 on segment 1, where the box
    // is at 2 + 8 t: t = 1/4, u = (1 + 1/4) / 2 = 5/8.
    const fs::path file =
        writePreset("wall.json", contactPreset(kSlidingKeyPoses, kUnitBox, "[" + wallAt(5) + "]"));
    const RunResult r = run({"contact", file.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // One line, the fields in the issue's order.
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_TRUE(r.out.ends_with("}\n")) << r.out;
    const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(r.out);
    std::vector<std::string> keys;
    for (const auto& [key, value] : ordered.items())
        keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"hit", "u", "segment", "t", "kind", "obstacle",
                                              "feature", "point", "normal"}));
    EXPECT_EQ(ordered.at("segment"), 1);
    EXPECT_EQ(ordered.at("obstacle"), 0);
    const std::string kind = ordered.at("kind").get<std::string>();
    EXPECT_TRUE(kind == "vertex-face" || kind == "face-vertex" || kind == "edge-edge") << kind;
    EXPECT_EQ(ordered.at("feature").size(), 2u);
    const json c = json::parse(r.out);
    EXPECT_NEAR(c.at("u").get<double>(), 0.625, 1e-12);
    EXPECT_NEAR(c.at("t").get<double>(), 0.25, 1e-12);
    const Vec3 point = vec3(c.at("point"));
    EXPECT_NEAR(point.x, 4.5, 1e-12);
    EXPECT_LE(std::abs(point.y), 0.5 + 1e-12);
    EXPECT_LE(std::abs(point.z), 0.5 + 1e-12);
    const Vec3 normal = vec3(c.at("normal"));
    EXPECT_NEAR(std::abs(normal.x), 1.0, 1e-12);
    EXPECT_NEAR(normal.y, 0.0, 1e-12);
    EXPECT_NEAR(normal.z, 0.0, 1e-12);
}

TEST_F(CliTest, ContactWithoutATouchOrWithoutObstaclesIsNoHit) {
    // The wall beside the path, and no scene at all.
    const std::string beside =
        R"([{"shape":"box","size":[1,4,4],"position":[5,3,0],"rotation":[0,0,0,1]}])";
    for (const std::string& obstacles : {beside, std::string("[]"), std::string()}) {
        const fs::path file =
            writePreset("miss.json", contactPreset(kSlidingKeyPoses, kUnitBox, obstacles));
        const RunResult r = run({"contact", file.string()});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(r.out, "{\"hit\":false}\n") << obstacles;
        const RunResult all = run({"contact", file.string(), "--all"});
        EXPECT_EQ(all.exitCode, 0) << all.err;
        EXPECT_EQ(all.out, "{\"contacts\":[]}\n") << obstacles;
    }
}

TEST_F(CliTest, ContactAllListsEveryIntervalsStartInOrderOfU) {
    // One segment from x = 0 to 10 through two walls, listed far one first: the box's front face
    // (0.5 + 10 u) meets the near wall's face (2.5) at u = 0.2 and the far one's (6.5) at 0.6.
    const std::string keys =
        R"([{"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[10,0,0],"rotation":[0,0,0,1]}])";
    const fs::path file = writePreset(
        "walls.json", contactPreset(keys, kUnitBox, "[" + wallAt(7) + "," + wallAt(3) + "]"));
    const RunResult first = run({"contact", file.string()});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const RunResult r = run({"contact", file.string(), "--all"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(r.out.starts_with("{\"contacts\":[\n{\"u\":")) << r.out;
    const json contacts = json::parse(r.out).at("contacts");
    ASSERT_GE(contacts.size(), 2u) << r.out;
    for (std::size_t i = 1; i < contacts.size(); ++i)
        EXPECT_LE(contacts[i - 1].at("u").get<double>(), contacts[i].at("u").get<double>());
    // The first is the first contact, field for field but "hit".
    json expected = json::parse(first.out);
    expected.erase("hit");
    EXPECT_EQ(contacts[0], expected);
    EXPECT_EQ(contacts[0].at("obstacle").get<int>(), 1);
    EXPECT_NEAR(contacts[0].at("u").get<double>(), 0.2, 1e-12);
    bool far = false;
    for (const json& c : contacts)
        far = far || (c.at("obstacle").get<int>() == 0 &&
                      std::abs(c.at("u").get<double>() - 0.6) <= 1e-12);
    EXPECT_TRUE(far) << r.out;
}

TEST_F(CliTest, ContactFollowsSchemeAndLevelsAndTouchesAtTheUEvalSamples) {
    const fs::path file =
        writePreset("turning.json", contactPreset(kTurningKeyPoses, kSlab, kTurningObstacles));
    const PresetLoadResult loaded = loadPreset(file);
    ASSERT_TRUE(loaded.ok()) << loaded.error->toString();
    const SceneMeshesResult scene = buildSceneMeshes(*loaded.preset, dir_, file.string());
    ASSERT_TRUE(scene.ok()) << scene.error->toString();
    ObstacleSet obstacles;
    obstacles.assign(scene.meshes->obstacles, scene.meshes->poses);
    std::vector<double> us;
    for (const std::vector<std::string>& options : {std::vector<std::string>{},
                                                    {"--scheme", "bspline", "--levels", "3"},
                                                    {"--scheme", "fourpoint", "--levels", "2"}}) {
        std::vector<std::string> call = {"contact", file.string()};
        call.insert(call.end(), options.begin(), options.end());
        const RunResult r = run(call);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const json c = json::parse(r.out);
        ASSERT_TRUE(c.at("hit").get<bool>()) << r.out;
        const double u = c.at("u").get<double>();
        us.push_back(u);
        // The solver in-process on the motion that eval samples, the same bit for bit.
        MotionSpec spec = loaded.preset->motion;
        if (!options.empty()) {
            spec.subdivision.scheme = *schemeFromName(options[1]);
            spec.subdivision.levels = std::stoi(options[3]);
        }
        Motion motion;
        motion.update(spec);
        ContactSolver solver;
        const std::optional<Contact> expected =
            solver.firstContact(motion.path(), scene.meshes->object, obstacles);
        ASSERT_TRUE(expected);
        EXPECT_EQ(u, expected->u);
        EXPECT_EQ(c.at("segment").get<int>(), expected->segment);
        EXPECT_EQ(c.at("t").get<double>(), expected->t);
        EXPECT_EQ(c.at("kind").get<std::string>(), contactKindName(expected->kind));
        EXPECT_EQ(vec3(c.at("point")), expected->point);
        // eval's pose at that u puts the contact point on the object's surface; it is on the
        // obstacle's too.
        std::vector<std::string> eval = {"eval",         file.string(), "--times",
                                         json(u).dump(), "--duration",  "1"};
        eval.insert(eval.end(), options.begin(), options.end());
        const RunResult e = run(eval);
        ASSERT_EQ(e.exitCode, 0) << e.err;
        const json sample = json::parse(e.out).at("samples").at(0);
        ASSERT_EQ(sample.at("u").get<double>(), u);
        const Pose pose =
            Pose::fromPositionRotation(vec3(sample.at("position")), quat(sample.at("rotation")));
        const Vec3 point = vec3(c.at("point"));
        EXPECT_LE(surfaceDistance(scene.meshes->object, pose, point), 1e-9) << options.size();
        EXPECT_LE(surfaceDistance(scene.meshes->obstacles[0], scene.meshes->poses[0], point), 1e-9);
    }
    // The options change the motion, and so the contact.
    EXPECT_NE(us[0], us[1]);
    EXPECT_NE(us[1], us[2]);
}

TEST_F(CliTest, ContactRefusesDecoupledMotionsPresetsWithoutMotionsAndBadOptions) {
    const fs::path decoupled = writePreset(
        "decoupled.json", contactPreset(kSlidingKeyPoses, kUnitBox, "[" + wallAt(5) + "]",
                                        R"(,"interpolation":"decoupled")"));
    const RunResult d = run({"contact", decoupled.string()});
    EXPECT_EQ(d.exitCode, 2);
    EXPECT_EQ(d.out, "");
    EXPECT_NE(d.err.find(decoupled.string() + ": motion.interpolation: "), std::string::npos)
        << d.err;
    EXPECT_NE(d.err.find("decoupled"), std::string::npos) << d.err;
    const RunResult bugs = run({"contact", preset("sumo-ring.json")});
    EXPECT_EQ(bugs.exitCode, 2);
    EXPECT_EQ(bugs.out, "");
    EXPECT_NE(bugs.err.find("has no motion section"), std::string::npos) << bugs.err;
    const std::string file = preset("default.json");
    for (const std::vector<std::string>& call : std::vector<std::vector<std::string>>{
             {"contact"},
             {"contact", file, "--all=yes"},
             {"contact", file, "--levels", "9"},
             {"contact", file, "--scheme", "spline"},
             {"contact", file, "--samples", "3"},
         }) {
        const RunResult r = run(call);
        EXPECT_EQ(r.exitCode, 2) << call.back();
        EXPECT_EQ(r.out, "") << call.back();
        EXPECT_TRUE(r.err.starts_with("motionlab-cli contact: ")) << r.err;
    }
}

// A missing OBJ (the moving object's) and a malformed one (an obstacle's, vertex index 0 on line
// 4: OBJ counts from 1) make command fail with the preset's field, the OBJ file and its line.
void expectObjErrors(CliTest& t, const std::string& command) {
    const fs::path missing = t.writePreset(
        "missing.json", contactPreset(kSlidingKeyPoses, R"({"mesh":"nowhere.obj"})", "[]"));
    const RunResult m = t.run({command, missing.string()});
    EXPECT_EQ(m.exitCode, 2) << command;
    EXPECT_EQ(m.out, "") << command;
    EXPECT_NE(m.err.find("motion.object"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("nowhere.obj"), std::string::npos) << m.err;
    std::ofstream(t.dir() / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n";
    const fs::path bad = t.writePreset(
        "bad.json",
        contactPreset(kSlidingKeyPoses, kUnitBox,
                      R"([{"mesh":"bad.obj","position":[5,0,0],"rotation":[0,0,0,1]}])"));
    const RunResult b = t.run({command, bad.string()});
    EXPECT_EQ(b.exitCode, 2) << command;
    EXPECT_EQ(b.out, "") << command;
    EXPECT_NE(b.err.find("scene.obstacles[0]"), std::string::npos) << b.err;
    // The OBJ file as resolved, and its line: "<folder>/bad.obj:4: ...".
    EXPECT_NE(b.err.find((t.dir() / "bad.obj").string() + ":4: "), std::string::npos) << b.err;
}

TEST_F(CliTest, ContactNamesAMissingOrMalformedObjFileAndItsLine) {
    expectObjErrors(*this, "contact");
}

TEST_F(CliStdinTest, ContactReadsThePresetFromStandardInputAndItsObjFilesFromTheWorkingFolder) {
    // A cube OBJ (the moving object) beside the preset: the file resolves it from the preset's
    // folder, standard input from the working folder.
    std::ofstream(dir_ / "cube.obj") << kCubeObj;
    const fs::path file = writePreset(
        "obj.json",
        contactPreset(kSlidingKeyPoses, R"({"mesh":"cube.obj"})", "[" + wallAt(5) + "]"));
    const RunResult fromFile = run({"contact", file.string()});
    ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
    EXPECT_NEAR(json::parse(fromFile.out).at("u").get<double>(), 0.625, 1e-12);
    const std::string cd = "cd " + test::shellQuote(dir_.string()) + " && ";
    const RunResult piped = runFed(cd + "cat obj.json |", {"contact", "-"});
    EXPECT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.out, fromFile.out);
    // From elsewhere, standard input does not find cube.obj, and says so naming <stdin>.
    const RunResult elsewhere = runWithInputFile(file, {"contact", "-"});
    EXPECT_EQ(elsewhere.exitCode, 2);
    EXPECT_EQ(elsewhere.out, "");
    EXPECT_NE(elsewhere.err.find("<stdin>"), std::string::npos) << elsewhere.err;
    EXPECT_NE(elsewhere.err.find("cube.obj"), std::string::npos) << elsewhere.err;
}

TEST_F(CliStdinTest, ContactAllOfANeedleTurningThroughATinySphereStaysWithinAGigabyte) {
    // A box 1e6 long and 1e-6 thick at rest, then turning in place through a sphere of radius
    // 1e-6 (sizes at the ends of their ranges): it starts touching, and --all lists that start
    // (and any later one) within a bounded memory. The shell's limit makes running out of it an
    // error (exit 1, "std::bad_alloc") instead of a machine that swaps.
    const fs::path file = writePreset(
        "needle.json",
        contactPreset(
            R"([{"position":[0,0,0],"rotation":[0,0,0,1]},)"
            R"({"position":[0,0,0],"rotation":[0,0,0,1]},)"
            R"({"position":[0,0,0],"rotation":[-0.9808960904272733,0,0,-0.1945324131976223]}])",
            R"({"shape":"box","size":[2e-6,1e-6,1e6]})",
            R"([{"shape":"sphere","radius":1e-6,"subdivision":2,"position":[0,0,0],)"
            R"("rotation":[0.2909797103408376,-0.5831583677811524,-0.36769754595421095,)"
            R"(0.6633668976939047]}])"));
    const RunResult first = run({"contact", file.string()});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_EQ(json::parse(first.out).at("u").get<double>(), 0.0);
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space for its shadow: no limit there.
    const char* const limit = "true |";
#else
    const char* const limit = "ulimit -v 1000000; true |";
#endif
    const RunResult all = runFed(limit, {"contact", file.string(), "--all"});
    EXPECT_EQ(all.exitCode, 0) << all.err;
    EXPECT_TRUE(all.out.starts_with("{\"contacts\":[\n{\"u\":0,")) << all.out.substr(0, 200);
}

TEST_F(CliTest, ContactOnTheShippedPresetsAgreesWithTheSamplingReference) {
    // contact-box: a box screwing down through a plate; flying-bunny: the bunny's OBJ flying
    // between the obstacles, which it never touches. The reference samples the motion eval
    // samples, 200 poses a refined segment, with an exact triangle test, then bisects.
    for (const char* name : {"contact-box.json", "flying-bunny.json"}) {
        const std::string file = preset(name);
        const RunResult r = run({"contact", file});
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
        const json c = json::parse(r.out);
        const PresetLoadResult loaded = loadPreset(file);
        ASSERT_TRUE(loaded.ok()) << name;
        const SceneMeshesResult scene =
            buildSceneMeshes(*loaded.preset, kSourceDir / "presets", file);
        ASSERT_TRUE(scene.ok()) << name;
        std::vector<test::RefObstacle> obstacles;
        for (std::size_t j = 0; j < scene.meshes->obstacles.size(); ++j)
            obstacles.push_back(
                test::referenceObstacle(scene.meshes->obstacles[j], scene.meshes->poses[j]));
        const Motion motion = motionOf(file);
        const std::optional<test::ReferenceContact> reference =
            test::referenceFirstContact(motion.path(), scene.meshes->object, obstacles, 200);
        EXPECT_EQ(c.at("hit").get<bool>(), reference.has_value()) << name << ": " << r.out;
        if (reference && c.at("hit").get<bool>()) {
            EXPECT_NEAR(c.at("u").get<double>(), reference->u, 1e-9) << name;
        }
    }
    EXPECT_EQ(run({"contact", preset("flying-bunny.json")}).out, "{\"hit\":false}\n");
}

TEST_F(CliTest, ValidateReadsTheMeshesAndNamesAMissingOrMalformedObjFile) {
    // Valid: the shapes are counted (a box of 12 triangles and two walls of 12).
    const fs::path good = writePreset(
        "good.json",
        contactPreset(kSlidingKeyPoses, kUnitBox, "[" + wallAt(5) + "," + wallAt(9) + "]"));
    const RunResult g = run({"validate", good.string()});
    ASSERT_EQ(g.exitCode, 0) << g.err;
    EXPECT_NE(g.out.find("; a box object and 2 obstacles (36 triangles)"), std::string::npos)
        << g.out;
    // The JSON is valid but an OBJ file is missing or malformed: not a usable preset.
    expectObjErrors(*this, "validate");
}

// [SECTION] warp

namespace {

// A preset of only a twister section: a sphere of subdivision 3 (642 vertices) warped by one
// handle grabbed at its top and pulled up and turned, the given mesh text replacing the sphere.
std::string twisterPreset(
    const std::string& mesh = R"({"shape":"sphere","radius":1,"subdivision":3})") {
    return R"({"format":"motionlab-preset","version":1,"name":"w","twister":{"mesh":)" + mesh +
           R"(,"handles":[{"grab":{"position":[0,1,0]},"pose":{"position":[0.5,2,0],
           "rotation":[0,0.3826834323650898,0,0.9238795325112867]},"radius":1.2}]}})";
}

}  // namespace

TEST_F(CliTest, WarpWritesTheWarpedMeshAsObjAndASummary) {
    const fs::path presetFile = writePreset("w.json", twisterPreset());
    const fs::path obj = dir() / "out.obj";
    const RunResult r = run({"warp", presetFile.string(), "--obj", obj.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");

    // What the warp gives, computed here.
    const PresetLoadResult loaded = loadPreset(presetFile);
    ASSERT_TRUE(loaded.ok());
    const TriMesh sphere = makeIcosphere(1.0, 3);
    TwisterWarp warp;
    ASSERT_FALSE(warp.assign(twisterHandles(*loaded.preset->twister)).has_value());
    std::size_t moved = 0;
    double farthest = 0.0;
    std::vector<Vec3> expected(sphere.positions.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        expected[i] = warp.apply(sphere.positions[i]);
        if (expected[i] == sphere.positions[i]) continue;
        ++moved;
        farthest = std::max(farthest, glm::length(expected[i] - sphere.positions[i]));
    }
    ASSERT_GT(moved, 0u);
    ASSERT_LT(moved, expected.size());

    const json summary = json::parse(r.out);
    EXPECT_EQ(r.out.back(), '\n');
    EXPECT_EQ(summary.at("vertices").get<std::size_t>(), 642u);
    EXPECT_EQ(summary.at("triangles").get<std::size_t>(), 1280u);
    EXPECT_EQ(summary.at("handles").get<int>(), 1);
    EXPECT_EQ(summary.at("moved").get<std::size_t>(), moved);
    EXPECT_EQ(summary.at("max_displacement").get<double>(), farthest);
    EXPECT_EQ(summary.size(), 5u);

    // The OBJ: the sphere's triangles, the warped positions (read back within a few ulps).
    const ObjReadResult read = readObjMesh(obj);
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_EQ(read.mesh->triangles, sphere.triangles);
    ASSERT_EQ(read.mesh->positions.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_LT(glm::length(read.mesh->positions[i] - expected[i]), 1e-14) << i;
    EXPECT_TRUE(readFile(obj).starts_with("# Warped by motionlab-cli warp: ")) << readFile(obj);

    // The same from standard input.
    const fs::path obj2 = dir() / "stdin.obj";
    std::string input = "<";
    input += test::shellQuote(presetFile.string());
    const RunResult piped = run({"warp", "-", "--obj", obj2.string()}, input);
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.out, r.out);
}

TEST_F(CliTest, WarpOfTheShippedPresetsMovesTheirMeshes) {
    for (const char* name : {"twister-bar.json", "twister-spork.json"}) {
        const fs::path obj = dir() / (std::string(name) + ".obj");
        const RunResult r = run({"warp", preset(name), "--obj", obj.string()});
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
        const json summary = json::parse(r.out);
        EXPECT_EQ(summary.at("handles").get<int>(), 2) << name;
        EXPECT_GT(summary.at("moved").get<std::size_t>(), 0u) << name;
        EXPECT_GT(summary.at("max_displacement").get<double>(), 0.5) << name;
        const ObjReadResult read = readObjMesh(obj);
        ASSERT_TRUE(read.ok()) << read.error;
        EXPECT_EQ(read.mesh->positions.size(), summary.at("vertices").get<std::size_t>());
    }
}

TEST_F(CliTest, WarpErrorsNameTheFileAndTheField) {
    const fs::path good = writePreset("w.json", twisterPreset());
    // No --obj: a usage error, nothing written.
    const RunResult noObj = run({"warp", good.string()});
    EXPECT_EQ(noObj.exitCode, 2);
    EXPECT_EQ(noObj.out, "");
    EXPECT_NE(noObj.err.find("--obj"), std::string::npos) << noObj.err;

    // No twister section.
    const fs::path obj = dir() / "out.obj";
    const RunResult none = run({"warp", preset("two-poses.json"), "--obj", obj.string()});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_EQ(none.out, "");
    EXPECT_NE(none.err.find("two-poses.json: twister: "), std::string::npos) << none.err;
    EXPECT_FALSE(fs::exists(obj));

    // A folder that does not exist.
    const fs::path nowhere = dir() / "missing" / "out.obj";
    const RunResult unwritable = run({"warp", good.string(), "--obj", nowhere.string()});
    EXPECT_EQ(unwritable.exitCode, 2);
    EXPECT_EQ(unwritable.out, "");
    EXPECT_NE(unwritable.err.find(nowhere.string()), std::string::npos) << unwritable.err;

    // A missing OBJ file as the mesh: the preset, the field and the OBJ file.
    const fs::path missing =
        writePreset("missing.json", twisterPreset(R"({"mesh":"no-such-bar.obj"})"));
    const RunResult noMesh = run({"warp", missing.string(), "--obj", obj.string()});
    EXPECT_EQ(noMesh.exitCode, 2);
    EXPECT_EQ(noMesh.out, "");
    EXPECT_NE(noMesh.err.find(missing.string() + ": twister.mesh.mesh: "), std::string::npos)
        << noMesh.err;
    EXPECT_NE(noMesh.err.find("no-such-bar.obj"), std::string::npos) << noMesh.err;
    EXPECT_FALSE(fs::exists(obj));

    // A bad handle: the loader's error at its field.
    const fs::path bad = writePreset(
        "bad.json", R"({"format":"motionlab-preset","version":1,"twister":{"mesh":{"shape":"dart"},
        "handles":[{"grab":{"position":[0,0,0]},"radius":-1}]}})");
    const RunResult badHandle = run({"warp", bad.string(), "--obj", obj.string()});
    EXPECT_EQ(badHandle.exitCode, 2);
    EXPECT_NE(badHandle.err.find("twister.handles[0].radius"), std::string::npos) << badHandle.err;
}

TEST_F(CliTest, ValidateDescribesATwister) {
    const fs::path file = writePreset("w.json", twisterPreset());
    const RunResult r = run({"validate", file.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, file.string() +
                         ": valid, no motion; a twister of a sphere (642 vertices) and 1 handle\n");
}

// [SECTION] sweep

namespace {

// A unit box sliding from x = 0 to 2, one screw (no subdivision).
const std::string kSlidingBox =
    R"({"format":"motionlab-preset","version":1,"motion":{"keyposes":[)"
    R"({"position":[0,0,0],"rotation":[0,0,0,1]},{"position":[2,0,0],"rotation":[0,0,0,1]}],)"
    R"("scheme":"polyscrew","object":{"shape":"box","size":[1,1,1]}}})"
    "\n";

}  // namespace

TEST_F(CliTest, SweepOfASlidingBoxIsTheStretchedBox) {
    const fs::path file = writePreset("slide.json", kSlidingBox);
    const fs::path obj = dir_ / "swept.obj";
    const RunResult r = run({"sweep", file.string(), "--voxel", "0.05", "--obj", obj.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // One line, the fields in the issue's order.
    EXPECT_TRUE(r.out.starts_with("{\"volume\":")) << r.out;
    EXPECT_NE(r.out.find(",\"samples\":81,\"voxel\":0.05}\n"), std::string::npos) << r.out;
    const std::size_t area = r.out.find(",\"area\":"), triangles = r.out.find(",\"triangles\":");
    EXPECT_TRUE(area != std::string::npos && triangles != std::string::npos && area < triangles);
    const json result = json::parse(r.out);
    EXPECT_NEAR(result.at("volume").get<double>(), 3.0, 0.03);      // (1 + 2) x 1 x 1
    EXPECT_NEAR(result.at("area").get<double>(), 14.0, 14 * 0.04);  // levelSetArea rounds edges
    // The OBJ file is the boundary: as many triangles, enclosing the volume, outward.
    const ObjReadResult mesh = readObjMesh(obj);
    ASSERT_TRUE(mesh.mesh) << mesh.error;
    EXPECT_EQ(static_cast<long long>(mesh.mesh->triangles.size()),
              result.at("triangles").get<long long>());
    double volume = 0.0;
    for (const auto& t : mesh.mesh->triangles)
        volume += glm::dot(mesh.mesh->positions[t[0]],
                           glm::cross(mesh.mesh->positions[t[1]], mesh.mesh->positions[t[2]])) /
                  6.0;
    EXPECT_NEAR(volume, 3.0, 0.03);
}

// A 1 x 0.6 x 0.8 box turned a full turn about its own vertical axis, a closed loop of three key
// poses: it sweeps the cylinder of its half-diagonal, pi R^2 h.
const std::string kTurningBox =
    R"({"format":"motionlab-preset","version":1,"motion":{"keyposes":[)"
    R"({"position":[0,0,0],"rotation":[0,0,0,1]},)"
    R"({"position":[0,0,0],"rotation":[0,0,0.8660254037844386,0.5]},)"
    R"({"position":[0,0,0],"rotation":[0,0,0.8660254037844387,-0.5]}],)"
    R"("closed":true,"scheme":"polyscrew","object":{"shape":"box","size":[1,0.6,0.8]}}})"
    "\n";

TEST_F(CliTest, SweepMethodMeshMeetsTheTurningBoxWithinOnePercent) {
    const fs::path file = writePreset("turn.json", kTurningBox);
    const double R = 0.5 * std::hypot(1.0, 0.6), cylinder = kPi * R * R * 0.8;
    const RunResult mesh = run({"sweep", file.string(), "--voxel", "0.05", "--method", "mesh"});
    ASSERT_EQ(mesh.exitCode, 0) << mesh.err;
    const double exact = json::parse(mesh.out).at("volume").get<double>();
    EXPECT_NEAR(exact, cylinder, 0.01 * cylinder);
    // The default resamples the box's level set: faster, and low where its edges turn.
    const RunResult resampled = run({"sweep", file.string(), "--voxel", "0.05"});
    ASSERT_EQ(resampled.exitCode, 0) << resampled.err;
    const double fast = json::parse(resampled.out).at("volume").get<double>();
    EXPECT_LT(fast, cylinder);
    EXPECT_NEAR(fast, cylinder, 0.02 * cylinder);
    EXPECT_EQ(run({"sweep", file.string(), "--voxel", "0.05", "--method", "resample"}).out,
              resampled.out);
    const RunResult bad = run({"sweep", file.string(), "--voxel", "0.05", "--method", "exact"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--method must be resample or mesh, got \"exact\""), std::string::npos)
        << bad.err;
}

TEST_F(CliTest, SweepRefusesBadVoxelsAndPresetsWithoutAMotion) {
    const fs::path file = writePreset("slide.json", kSlidingBox);
    const RunResult missing = run({"sweep", file.string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("--voxel H is required"), std::string::npos) << missing.err;
    const RunResult zero = run({"sweep", file.string(), "--voxel", "0"});
    EXPECT_EQ(zero.exitCode, 2);
    EXPECT_NE(zero.err.find("--voxel must be > 0, got 0"), std::string::npos) << zero.err;
    const RunResult nan = run({"sweep", file.string(), "--voxel", "nan"});
    EXPECT_EQ(nan.exitCode, 2);
    EXPECT_NE(nan.err.find("--voxel"), std::string::npos) << nan.err;
    const RunResult fine = run({"sweep", file.string(), "--voxel", "0.001"});
    EXPECT_EQ(fine.exitCode, 2);
    EXPECT_NE(fine.err.find(": --voxel: the sweep's bounding box holds "), std::string::npos)
        << fine.err;
    EXPECT_NE(fine.err.find("a voxel of at least "), std::string::npos) << fine.err;
    EXPECT_EQ(fine.out, "");
    const RunResult adaptivity =
        run({"sweep", file.string(), "--voxel", "0.1", "--adaptivity", "2"});
    EXPECT_EQ(adaptivity.exitCode, 2);
    EXPECT_NE(adaptivity.err.find("--adaptivity"), std::string::npos) << adaptivity.err;
    const RunResult none = run(
        {"sweep", std::string(MOTIONLAB_SOURCE_DIR) + "/presets/forest.json", "--voxel", "0.1"});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.err.find("has no motion section"), std::string::npos) << none.err;
}

// [SECTION] export

namespace {

// A CSV file: its header line and its rows of numbers (every cell must be a number).
struct CsvTable {
    std::string header;
    std::vector<std::vector<double>> rows;
};

CsvTable parseCsv(const std::string& text) {
    CsvTable table;
    std::istringstream in(text);
    std::getline(in, table.header);
    for (std::string line; std::getline(in, line);) {
        std::vector<double>& row = table.rows.emplace_back();
        std::size_t begin = 0;
        while (begin <= line.size()) {
            const std::size_t end = std::min(line.find(',', begin), line.size());
            const std::string cell = line.substr(begin, end - begin);
            std::size_t used = 0;
            double v = std::nan("");
            try {
                v = std::stod(cell, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            EXPECT_EQ(used, cell.size()) << "not a number: '" << cell << "' in " << line;
            EXPECT_TRUE(std::isfinite(v)) << line;
            row.push_back(v);
            begin = end + 1;
        }
    }
    return table;
}

// The little-endian 32-bit word at offset of bytes.
std::uint32_t word(const std::string& bytes, std::size_t offset) {
    std::uint32_t w = 0;
    for (int i = 3; i >= 0; --i)
        w = (w << 8) | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(i)]);
    return w;
}

}  // namespace

TEST_F(CliTest, ExportWritesGltfGlbAndCsvAndSaysWhatItWrote) {
    const fs::path gltf = dir_ / "motion.gltf", glb = dir_ / "motion.glb", csv = dir_ / "m.csv";
    const RunResult r =
        run({"export", preset("screwbender.json"), "--gltf", gltf.string(), "--csv", csv.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const std::vector<json> lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u) << r.out;
    // 4 s (the default duration) at 60 frames a second: 241 samples, 0 to 4 s.
    EXPECT_EQ(lines[0].at("file"), gltf.string());
    EXPECT_EQ(lines[0].at("format"), "gltf");
    EXPECT_EQ(lines[0].at("content"), "motion");
    EXPECT_EQ(lines[0].at("frames"), 241);
    EXPECT_EQ(lines[1].at("file"), csv.string());
    EXPECT_EQ(lines[1].at("format"), "csv");
    EXPECT_EQ(lines[1].at("frames"), 241);
    EXPECT_FALSE(lines[1].contains("nodes"));
    const std::string gltfText = readFile(gltf), csvText = readFile(csv);
    EXPECT_EQ(lines[0].at("bytes").get<std::size_t>(), gltfText.size());
    EXPECT_EQ(lines[1].at("bytes").get<std::size_t>(), csvText.size());

    // .gltf: one JSON file, its buffer embedded as base64; as many nodes as printed.
    const json doc = json::parse(gltfText);
    EXPECT_EQ(doc.at("asset").at("version"), "2.0");
    ASSERT_EQ(doc.at("buffers").size(), 1u);
    EXPECT_TRUE(doc["buffers"][0].at("uri").get<std::string>().starts_with(
        "data:application/octet-stream;base64,"));
    EXPECT_EQ(doc.at("nodes").size(), lines[0].at("nodes").get<std::size_t>());
    // The moving object, the key poses' triads and no obstacles (screwbender has none).
    EXPECT_GT(doc.at("nodes").size(), 6u);
    ASSERT_EQ(doc.at("animations").size(), 1u);

    // .glb: the binary container, its header's length the file's.
    const RunResult b = run({"export", preset("screwbender.json"), "--gltf", glb.string()});
    ASSERT_EQ(b.exitCode, 0) << b.err;
    const std::string binary = readFile(glb);
    ASSERT_GE(binary.size(), 20u);
    EXPECT_EQ(binary.substr(0, 4), "glTF");
    EXPECT_EQ(word(binary, 4), 2u);
    EXPECT_EQ(word(binary, 8), binary.size());
    const json glbLine = json::parse(b.out);
    EXPECT_EQ(glbLine.at("format"), "glb");
    EXPECT_EQ(glbLine.at("bytes").get<std::size_t>(), binary.size());
    EXPECT_EQ(glbLine.at("nodes"), lines[0].at("nodes"));
    EXPECT_EQ(glbLine.at("frames"), 241);

    // --no-keyposes leaves only the moving object's node(s).
    const RunResult bare =
        run({"export", preset("screwbender.json"), "--gltf", gltf.string(), "--no-keyposes"});
    ASSERT_EQ(bare.exitCode, 0) << bare.err;
    EXPECT_EQ(json::parse(bare.out).at("nodes").get<std::size_t>() + 6,
              lines[0].at("nodes").get<std::size_t>());
}

TEST_F(CliTest, ExportCsvOfAMotionIsEvalAtTheSameTimes) {
    const fs::path csv = dir_ / "m.csv";
    // 3.3 s at 24 frames a second: 80 samples on the grid and the end time, 3.3 s.
    const RunResult r = run({"export", preset("default.json"), "--csv", csv.string(), "--fps", "24",
                             "--duration", "3.3", "--levels", "2", "--scheme", "bspline"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const CsvTable table = parseCsv(readFile(csv));
    EXPECT_EQ(table.header, "u,time,px,py,pz,qx,qy,qz,qw");
    ASSERT_EQ(table.rows.size(), 81u);
    EXPECT_EQ(json::parse(r.out).at("frames"), 81);
    std::string times;
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
        ASSERT_EQ(table.rows[k].size(), 9u);
        const double t = table.rows[k][1];
        EXPECT_NEAR(t, k == 80 ? 3.3 : static_cast<double>(k) / 24.0, 1e-12) << k;
        if (k > 0) times += ',';
        times += text::formatNumber(t);
    }
    EXPECT_EQ(table.rows.front()[0], 0.0);
    EXPECT_EQ(table.rows.back()[0], 1.0);
    // eval at the same times, the same motion: the same u and poses, to the last bit.
    const RunResult e = run({"eval", preset("default.json"), "--times", times, "--duration", "3.3",
                             "--levels", "2", "--scheme", "bspline", "--format", "csv"});
    ASSERT_EQ(e.exitCode, 0) << e.err;
    const CsvTable evaluated = parseCsv(e.out);
    ASSERT_EQ(evaluated.rows.size(), table.rows.size());
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
        const std::vector<double>& x = table.rows[k];
        const std::vector<double>& y = evaluated.rows[k];  // time,u,px,...,qw
        EXPECT_EQ(x[1], y[0]) << k;
        EXPECT_EQ(x[0], y[1]) << k;
        for (int c = 2; c < 5; ++c)
            EXPECT_EQ(x[static_cast<std::size_t>(c)], y[static_cast<std::size_t>(c)]) << k;
        const Quat qx(x[8], x[5], x[6], x[7]), qy(y[8], y[5], y[6], y[7]);
        EXPECT_TRUE(sameRotation(qx, qy)) << k;
    }
    // Consecutive quaternions on one hemisphere.
    for (std::size_t k = 1; k < table.rows.size(); ++k) {
        double dot = 0.0;
        for (std::size_t c = 5; c < 9; ++c)
            dot += table.rows[k][c] * table.rows[k - 1][c];
        EXPECT_GT(dot, 0.0) << k;
    }
}

TEST_F(CliTest, ExportRefusesBadOptionsNamingThem) {
    const std::string motion = preset("screwbender.json"), bugs = preset("sumo-ring.json");
    const std::string out = (dir_ / "out.glb").string(), csv = (dir_ / "out.csv").string();
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"export", motion}, "--gltf OUT.gltf|OUT.glb or --csv OUT.csv is required"},
        {{"export", motion, "--gltf", (dir_ / "out.obj").string()},
         "--gltf must name a .gltf or .glb file, got \""},
        {{"export", motion, "--gltf", csv}, "--gltf must name a .gltf or .glb file"},
        {{"export", motion, "--csv", out}, "--csv must name a .csv file"},
        {{"export", motion, "--gltf", out, "--fps", "0"}, "--fps must be a number from 1 to 1000"},
        {{"export", motion, "--gltf", out, "--fps", "1001"}, "--fps must be a number from 1"},
        {{"export", motion, "--gltf", out, "--fps", "nan"}, "--fps must be a number"},
        {{"export", motion, "--gltf", out, "--duration", "0"},
         "--duration must be a number from 0.001 to 1e+06, got '0'"},
        {{"export", motion, "--gltf", out, "--duration", "-1"}, "--duration must be a number"},
        {{"export", motion, "--gltf", out, "--duration", "inf"}, "--duration must be a number"},
        {{"export", bugs, "--gltf", out, "--steps", "-1"}, "--steps"},
        {{"export", bugs, "--gltf", out, "--steps", "10", "--duration", "1"},
         "--steps and --duration exclude each other"},
        {{"export", motion, "--gltf", out, "--content", "walk"}, "--content"},
        {{"export", motion, "--gltf", out, "--steps", "10"},
         "--steps is used only for a bug world"},
        {{"export", motion, "--gltf", out, "--levels", "9"}, "--levels"},
        {{"export", motion, "--gltf", out, "--colour"}, "--colour"},
        {{"export", bugs, "--gltf", out, "--content", "motion"}, "has no motion section"},
        {{"export", motion, "--gltf", out, "--content", "bugs"}, "has no bugs section"},
        {{"export", preset("twister-bar.json"), "--gltf", out},
         "has neither a motion nor a bug world to export"},
        {{"export", (dir_ / "missing.json").string(), "--gltf", out}, "missing.json"},
        // Over the limits of one export: refused before anything is built, naming the preset
        // and the option that lowers it.
        {{"export", motion, "--csv", csv, "--duration", "1000000", "--fps", "1000"},
         "error: " + motion +
             ": --fps: the motion's 1e+06 s at 1000 samples per second are "
             "over the limit of 5000000 samples of one export"},
        {{"export", bugs, "--gltf", out, "--steps", "1000000000"},
         "error: " + bugs + ": --steps: 1000000001 states of "},
    };
    for (const Case& c : cases) {
        std::string where;
        for (const std::string& a : c.args)
            where += " " + a;
        const RunResult r = run(c.args);
        EXPECT_EQ(r.exitCode, 2) << where << "\n" << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << where << "\n" << r.err;
        EXPECT_EQ(r.out, "") << where;
        EXPECT_FALSE(fs::exists(out)) << where;
        EXPECT_FALSE(fs::exists(csv)) << where;
    }
}

TEST_F(CliTest, ExportToAMissingFolderFailsNamingItAndLeavesAnOldFileAsItWas) {
    const fs::path missing = dir_ / "no-such-folder" / "out.glb";
    const RunResult r = run({"export", preset("screwbender.json"), "--gltf", missing.string()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(missing.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(missing.parent_path()));
    // A file where the folder should be.
    std::ofstream(dir_ / "plain") << "a file";
    const fs::path underFile = dir_ / "plain" / "out.csv";
    const RunResult f = run({"export", preset("screwbender.json"), "--csv", underFile.string()});
    EXPECT_EQ(f.exitCode, 1);
    EXPECT_NE(f.err.find("cannot write " + underFile.string() + ": " + (dir_ / "plain").string() +
                         " is not a folder"),
              std::string::npos)
        << f.err;
    fs::remove(dir_ / "plain");

    // A failed call leaves the previous file byte for byte; nothing is left beside it.
    const fs::path old = dir_ / "old.gltf";
    std::ofstream(old) << "previous";
    EXPECT_EQ(
        run({"export", preset("screwbender.json"), "--gltf", old.string(), "--fps", "0"}).exitCode,
        2);
    EXPECT_EQ(readFile(old), "previous");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_))
        ++entries;
    EXPECT_EQ(entries, 3u);  // old.gltf, stdout, stderr
}

TEST_F(CliTest, ExportWarnsAboutOptionsThatChangeNothing) {
    const fs::path out = dir_ / "bugs.glb";
    const RunResult r = run({"export", preset("sumo-ring.json"), "--gltf", out.string(), "--steps",
                             "30", "--no-keyposes", "--no-obstacles", "--scheme", "bspline"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("warning: --no-keyposes is used only by the glTF export of a motion"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("warning: --no-obstacles is used only"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("warning: --scheme, --levels and --s are used only by a motion"),
              std::string::npos)
        << r.err;
    const json line = json::parse(r.out);
    EXPECT_EQ(line.at("content"), "bugs");
    EXPECT_EQ(line.at("format"), "glb");
    EXPECT_TRUE(fs::exists(out));
    // A CSV has no key poses either.
    const RunResult csv = run({"export", preset("screwbender.json"), "--csv",
                               (dir_ / "m.csv").string(), "--no-keyposes"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_NE(csv.err.find("warning: --no-keyposes is used only"), std::string::npos) << csv.err;
}

TEST_F(CliTest, ExportCsvOfABugWorldIsSimulateAtTheSameSteps) {
    // Every 3rd step (60 steps a second at 20 states a second) and the last, as simulate
    // --every 3 prints them; --duration 1 is 60 steps.
    const fs::path csv = dir_ / "bugs.csv";
    const std::string file = preset("forest.json");
    const RunResult r =
        run({"export", file, "--csv", csv.string(), "--fps", "20", "--duration", "1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json line = json::parse(r.out);
    EXPECT_EQ(line.at("content"), "bugs");
    EXPECT_EQ(line.at("frames"), 21);
    const RunResult s = run({"simulate", file, "--steps", "60", "--every", "3"});
    ASSERT_EQ(s.exitCode, 0) << s.err;
    std::vector<json> states = jsonLines(s.out);
    states.pop_back();  // the summary
    ASSERT_EQ(states.size(), 21u);

    const CsvTable table = parseCsv(readFile(csv));
    ASSERT_TRUE(table.header.starts_with("step,time,id,x,y,heading,vx,vy,omega,out,foot0_x,"))
        << table.header;
    const std::size_t bugs = states[0].at("bugs").size();
    const std::size_t legs = states[0]["bugs"][0].at("feet").size();
    ASSERT_EQ(table.rows.size(), states.size() * bugs);
    std::size_t row = 0;
    for (const json& state : states) {
        for (const json& bug : state.at("bugs")) {
            const std::vector<double>& x = table.rows[row++];
            ASSERT_EQ(x.size(), 10 + 4 * legs);
            const double step = state.at("step").get<double>();
            EXPECT_EQ(x[0], step);
            EXPECT_EQ(x[1], step / 60.0);
            EXPECT_EQ(x[2], bug.at("id").get<double>());
            const char* fields[] = {"x", "y", "heading", "vx", "vy", "omega"};
            for (std::size_t c = 0; c < 6; ++c)
                EXPECT_EQ(x[3 + c], bug.at(fields[c]).get<double>()) << fields[c] << " " << row;
            EXPECT_EQ(x[9], bug.at("out").get<bool>() ? 1.0 : 0.0);
            for (std::size_t k = 0; k < legs; ++k) {
                const json& foot = bug["feet"][k];
                EXPECT_EQ(x[10 + 4 * k], foot.at("x").get<double>());
                EXPECT_EQ(x[11 + 4 * k], foot.at("y").get<double>());
                EXPECT_EQ(x[12 + 4 * k], foot.at("z").get<double>());
                EXPECT_EQ(x[13 + 4 * k], foot.at("down").get<bool>() ? 1.0 : 0.0);
            }
        }
    }
}

TEST_F(CliTest, ExportTakesExtensionsInAnyCaseAndPrintsAnyFileNameAsJson) {
    const fs::path file = dir_ / "we\"ird \\ name.GLB";
    const RunResult r = run({"export", preset("two-poses.json"), "--gltf", file.string(), "--fps",
                             "10", "--duration", "1"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json line = json::parse(r.out);
    EXPECT_EQ(line.at("file"), file.string());
    EXPECT_EQ(line.at("format"), "glb");
    EXPECT_EQ(line.at("frames"), 11);  // 0 to 1 s at 10 a second
    EXPECT_EQ(readFile(file).substr(0, 4), "glTF");
}
