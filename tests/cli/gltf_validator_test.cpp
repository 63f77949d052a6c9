// The Khronos glTF validator on what the real motionlab-cli exports: an exported motion, a bug
// world and a mesh with obstacles, each as .gltf and as .glb, must give no error and no warning.
// The validator (npm gltf-validator) is installed by scripts/deps.sh into the folder CMake
// passes as MOTIONLAB_GLTF_VALIDATOR_DIR, run with the node CMake found
// (MOTIONLAB_NODE_PATH) through tests/export/validate-gltf.js. Without them the tests fail,
// saying to run scripts/deps.sh: they never skip.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSourceDir = MOTIONLAB_SOURCE_DIR;
const std::string kCli = MOTIONLAB_CLI_PATH;
const std::string kNode = MOTIONLAB_NODE_PATH;  // empty when CMake found no node
const fs::path kValidatorDir = MOTIONLAB_GLTF_VALIDATOR_DIR;
const fs::path kScript = kSourceDir / "tests" / "export" / "validate-gltf.js";

struct Output {
    int exitCode = -1;
    std::string text;  // stdout and stderr together
};

Output runShell(const std::vector<std::string>& words) {
    std::string command;
    for (const std::string& w : words)
        command.append(command.empty() ? "" : " ").append(motionlab::test::shellQuote(w));
    command += " 2>&1";
    const motionlab::test::ShellResult shell = motionlab::test::runShell(command);
    Output result;
    result.exitCode = shell.exitCode;
    result.text = shell.out;
    return result;
}

// Why the validator cannot run here, or empty when it can.
std::string validatorMissing() {
    if (kNode.empty())
        return "node was not found when CMake configured the build: run scripts/deps.sh (it "
               "installs Debian's nodejs), then configure again";
    if (!fs::exists(kValidatorDir / "node_modules" / "gltf-validator" / "package.json"))
        return "the glTF validator is not installed in " + kValidatorDir.string() +
               ": run scripts/deps.sh (it installs the npm package gltf-validator there)";
    return {};
}

Output validate(const fs::path& file) {
    return runShell(
        {kNode, kScript.string(), "--validator", kValidatorDir.string(), file.string()});
}

class GltfValidatorTest : public ::testing::Test {
  public:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("motionlab-gltf-validator-test-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Exports presets/<preset> to dir/<stem>.<extension> with the extra arguments and validates
    // the file: exit 0 and a report of 0 errors and 0 warnings.
    void exportAndValidate(const std::string& preset, const std::vector<std::string>& extra) {
        const std::string missing = validatorMissing();
        ASSERT_TRUE(missing.empty()) << missing;
        for (const std::string extension : {".gltf", ".glb"}) {
            SCOPED_TRACE(preset + " as " + extension);
            const fs::path file = dir_ / (fs::path(preset).stem().string() + extension);
            std::vector<std::string> words = {kCli, "export",
                                              (kSourceDir / "presets" / preset).string(), "--gltf",
                                              file.string()};
            words.insert(words.end(), extra.begin(), extra.end());
            const Output exported = runShell(words);
            ASSERT_EQ(exported.exitCode, 0) << exported.text;
            ASSERT_TRUE(fs::exists(file));
            const Output report = validate(file);
            EXPECT_EQ(report.exitCode, 0) << report.text;
            EXPECT_NE(report.text.find(": 0 errors, 0 warnings,"), std::string::npos)
                << report.text;
        }
    }

  protected:
    fs::path dir_;
};

}  // namespace

TEST_F(GltfValidatorTest, TheValidatorIsInstalled) {
    const std::string missing = validatorMissing();
    ASSERT_TRUE(missing.empty()) << missing;
    const Output version =
        runShell({kNode, "-p", "require(process.argv[1]).version",
                  (kValidatorDir / "node_modules" / "gltf-validator" / "package.json").string()});
    EXPECT_EQ(version.exitCode, 0) << version.text;
    EXPECT_FALSE(version.text.empty());
}

// The runner fails on what the validator reports as an error: a node naming a mesh that does
// not exist. Without this, a runner that passed everything would pass the tests below.
TEST_F(GltfValidatorTest, TheRunnerFailsOnAnError) {
    const std::string missing = validatorMissing();
    ASSERT_TRUE(missing.empty()) << missing;
    const fs::path bad = dir_ / "bad.gltf";
    std::ofstream(bad) << R"({"asset":{"version":"2.0"},"nodes":[{"mesh":3}]})";
    const Output report = validate(bad);
    EXPECT_EQ(report.exitCode, 1) << report.text;
    EXPECT_NE(report.text.find("1 errors"), std::string::npos) << report.text;
    EXPECT_NE(report.text.find("UNRESOLVED_REFERENCE"), std::string::npos) << report.text;
}

// ... and on a warning alone: an asset of glTF 2.1, a minor version the validator does not
// know (UNKNOWN_ASSET_MINOR_VERSION).
TEST_F(GltfValidatorTest, TheRunnerFailsOnAWarning) {
    const std::string missing = validatorMissing();
    ASSERT_TRUE(missing.empty()) << missing;
    const fs::path warned = dir_ / "warned.gltf";
    std::ofstream(warned) << R"({"asset":{"version":"2.1"}})";
    const Output report = validate(warned);
    EXPECT_EQ(report.exitCode, 1) << report.text;
    EXPECT_NE(report.text.find("0 errors, 1 warnings"), std::string::npos) << report.text;
}

TEST_F(GltfValidatorTest, AnExportedMotionHasNoErrorsAndNoWarnings) {
    exportAndValidate("screwbender.json", {});
}

// 3.3 s at 24 frames a second: the last sample (79.2 frames) is at the end time, not on the grid.
TEST_F(GltfValidatorTest, AnExportedMotionOffTheFrameGridHasNoErrorsAndNoWarnings) {
    exportAndValidate("default.json", {"--fps", "24", "--duration", "3.3"});
}

TEST_F(GltfValidatorTest, AnExportedBugWorldHasNoErrorsAndNoWarnings) {
    exportAndValidate("sumo-ring.json", {});
}

TEST_F(GltfValidatorTest, AnExportedForestHasNoErrorsAndNoWarnings) {
    exportAndValidate("forest.json", {});
}

TEST_F(GltfValidatorTest, AMeshWithObstaclesHasNoErrorsAndNoWarnings) {
    exportAndValidate("flying-bunny.json", {});
}

TEST_F(GltfValidatorTest, ABoxIntoAWallHasNoErrorsAndNoWarnings) {
    exportAndValidate("contact-box.json", {"--no-keyposes"});
}
