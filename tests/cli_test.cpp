// End-to-end tests of the motionlab-cli binary: run it as a user would, parse what it prints.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "polyscrew.h"
#include "preset.h"

using namespace motionlab;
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

// Single-quotes s for the shell.
std::string quote(const std::string& s) {
    std::string q(1, '\'');
    for (char c : s) {
        if (c == '\'') {
            q.append("'\\''");
        } else {
            q.push_back(c);
        }
    }
    q.push_back('\'');
    return q;
}

class CliTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("motionlab-cli-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    RunResult run(const std::vector<std::string>& args) {
        std::string command = quote(kCli);
        for (const std::string& a : args)
            command.append(" ").append(quote(a));
        const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
        command.append(" >").append(quote(out.string())).append(" 2>").append(quote(err.string()));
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

    fs::path dir_;
};

Polyscrew motionOf(const std::string& file) {
    const PresetLoadResult r = loadPreset(file);
    EXPECT_TRUE(r.ok()) << file;
    const std::vector<Pose> poses = toPoses(r.preset->motion.keyPoses);
    return Polyscrew(poses, r.preset->motion.closed, r.preset->motion.interpolation);
}

Vec3 vec3(const json& j) {
    return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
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
    const Polyscrew motion = motionOf(file);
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
    const Polyscrew motion = motionOf(file);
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
        {"screws", file, "--samples", "3"},
        {"validate", "-x"},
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
    for (const char* name : {"eval", "screws", "validate"}) {
        EXPECT_NE(top.out.find(name), std::string::npos);
        const RunResult r = run({name, "--help"});
        EXPECT_EQ(r.exitCode, 0) << name;
        EXPECT_NE(r.out.find(std::string("usage: motionlab-cli ") + name), std::string::npos)
            << r.out;
    }
    EXPECT_NE(run({"eval", "--help"}).out.find("--samples"), std::string::npos);
}
