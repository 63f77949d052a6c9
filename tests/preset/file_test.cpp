// Preset files (preset/file.cpp): loading with an error for every kind of file that is not a
// preset, and the atomic save that leaves the old file or the new one and no temporary file.
// [SECTION] Helpers
// [SECTION] Loading
// [SECTION] Atomic save
#include <gtest/gtest.h>

#include <sys/stat.h>  // mkfifo
#include <sys/wait.h>  // waitpid
#include <unistd.h>    // getpid, geteuid, fork, setuid

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] Helpers

namespace {

namespace fs = std::filesystem;

// A fresh empty folder for each test, removed afterwards.
class PresetFile : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        dir_ = fs::temp_directory_path() /
               ("motionlab-preset-test-" + std::to_string(::getpid()) + "-" + test);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir_, ec);
    }

    fs::path dir_;
};

Preset twoPosePreset(const std::string& name) {
    Preset preset;
    preset.name = name;
    preset.motion.keyPoses = {KeyPose{Vec3(0, 0, 0), Quat(1, 0, 0, 0)},
                              KeyPose{Vec3(4, 1, 0), Quat(0.8, 0, 0.6, 0)}};
    return preset;
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary) << text;
}

// The names in folder, sorted: shows any temporary file a save left behind.
std::vector<std::string> entries(const fs::path& folder) {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The uid and gid of "nobody" on Debian.
constexpr uid_t kNobody = 65534;

// Runs job with permission checks in force and returns the text it returns. As root (CI runs
// tests as root, and root bypasses file permissions), job runs in a forked child that has
// switched to the user nobody, and its text comes back through a pipe; a child that cannot
// drop its privileges returns "setuid failed".
std::string runUnprivileged(const std::function<std::string()>& job) {
    if (::geteuid() != 0) return job();
    int fds[2];
    if (::pipe(fds) != 0) return "pipe failed";
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        std::string text =
            (::setgid(kNobody) == 0 && ::setuid(kNobody) == 0) ? job() : "setuid failed";
        const char* p = text.data();
        std::size_t left = text.size();
        while (left > 0) {
            const ssize_t n = ::write(fds[1], p, left);
            if (n <= 0) break;
            p += n;
            left -= static_cast<std::size_t>(n);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return text;
}

// Gives folder (and everything in it) to nobody, so that its mode bits bind nobody as owner.
void giveToNobody(const fs::path& folder) {
    if (::geteuid() != 0) return;
    EXPECT_EQ(::chown(folder.c_str(), kNobody, kNobody), 0);
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
        EXPECT_EQ(::chown(e.path().c_str(), kNobody, kNobody), 0);
}

void expectFileError(const std::optional<PresetDiagnostic>& error, const fs::path& file,
                     std::initializer_list<std::string> parts) {
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->file, file.string());
    EXPECT_EQ(error->path, "");
    for (const std::string& part : parts)
        EXPECT_TRUE(contains(error->message, part))
            << "message: " << error->message << "\nexpected to contain: " << part;
}

}  // namespace

// [SECTION] Loading

TEST_F(PresetFile, LoadingAMissingFileIsAnError) {
    const fs::path file = dir_ / "nowhere.json";
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, file, {"file not found"});
    EXPECT_EQ(r.error->toString(), file.string() + ": file not found");
}

TEST_F(PresetFile, LoadingAFolderIsAnError) {
    const PresetLoadResult r = loadPreset(dir_);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, dir_, {"is a folder, not a preset file"});
}

TEST_F(PresetFile, LoadingADeviceIsAnError) {
    const PresetLoadResult r = loadPreset("/dev/zero");
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, "/dev/zero", {"is not a regular file"});
}

TEST_F(PresetFile, LoadingAnUnreadableFileIsAnError) {
    const fs::path file = dir_ / "secret.json";
    writeText(file, serializePreset(twoPosePreset("secret")));
    giveToNobody(dir_);
    fs::permissions(file, fs::perms::none);
    const std::string message = runUnprivileged([&] {
        const PresetLoadResult r = loadPreset(file);
        return r.ok() ? std::string("loaded") : r.error->toString();
    });
    EXPECT_EQ(message, file.string() + ": cannot be read: Permission denied");
}

TEST_F(PresetFile, LoadingAnEmptyFileIsAnError) {
    const fs::path file = dir_ / "empty.json";
    writeText(file, "");
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    expectFileError(r.error, file, {"the file is empty"});
}

TEST_F(PresetFile, LoadErrorsNameTheFileAndTheField) {
    const fs::path file = dir_ / "bad.json";
    writeText(file, withFirstKeyPose("[0, 0, \"z\"]", "[0, 0, 0, 1]"));
    const PresetLoadResult r = loadPreset(file);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->toString(), file.string() +
                                       ": motion.keyposes[0].position[2]: expected a number, "
                                       "found the string \"z\"");
}

// [SECTION] Atomic save

TEST_F(PresetFile, SaveThenLoadGivesTheSamePresetBitExact) {
    const fs::path file = dir_ / "motion.json";
    Preset preset = twoPosePreset("saved");
    preset.motion.keyPoses[1].position = Vec3(0.1, 1.0 / 3.0, -2.5e-300);
    ASSERT_FALSE(savePreset(file, preset).has_value());
    EXPECT_EQ(readText(file), serializePreset(preset));
    const PresetLoadResult r = loadPreset(file);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    expectBitExact(preset, *r.preset);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveReplacesAnExistingFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    ASSERT_FALSE(savePreset(file, twoPosePreset("new")).has_value());
    EXPECT_EQ(readText(file), serializePreset(twoPosePreset("new")));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveKeepsThePermissionsOfTheReplacedFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    const fs::perms mode = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read;
    fs::permissions(file, mode);
    ASSERT_FALSE(savePreset(file, twoPosePreset("new")).has_value());
    EXPECT_EQ(fs::status(file).permissions(), mode);
}

TEST_F(PresetFile, SavingIntoAMissingFolderFailsCleanly) {
    const fs::path file = dir_ / "missing" / "motion.json";
    const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
    expectFileError(error, file, {"not saved", "the folder", "missing", "does not exist"});
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
    EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(PresetFile, FailedSaveLeavesTheTargetIntactAndNoTemporaryFile) {
    // The target is a folder that holds a file: the rename fails even for root.
    const fs::path file = dir_ / "motion.json";
    fs::create_directory(file);
    writeText(file / "keep.txt", "keep me");
    const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
    expectFileError(error, file, {"not saved", "cannot replace the file"});
    EXPECT_EQ(readText(file / "keep.txt"), "keep me");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
    EXPECT_EQ(entries(file), std::vector<std::string>{"keep.txt"});
}

TEST_F(PresetFile, SaveDoesNotReplaceAFileThatIsNotRegular) {
    // rename would replace a FIFO (or a device) with a regular file; the save refuses instead.
    const fs::path file = dir_ / "pipe.json";
    ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0);
    expectFileError(savePreset(file, twoPosePreset("x")), file,
                    {"not saved", "exists and is not a regular file"});
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(file)));
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"pipe.json"});
}

TEST_F(PresetFile, SavingIntoAReadOnlyFolderFailsAndKeepsTheOldFile) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    giveToNobody(dir_);
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string message = runUnprivileged([&] {
        const std::optional<PresetDiagnostic> error = savePreset(file, twoPosePreset("x"));
        return error ? error->toString() : std::string("saved");
    });
    fs::permissions(dir_, fs::perms::owner_all);
    EXPECT_EQ(message, file.string() +
                           ": not saved: cannot create a temporary file in the folder: "
                           "Permission denied");
    EXPECT_EQ(readText(file), "old content");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveRefusesAPresetThatWouldNotLoad) {
    const fs::path file = dir_ / "motion.json";
    writeText(file, "old content");
    Preset onePose = twoPosePreset("x");
    onePose.motion.keyPoses.pop_back();
    const std::optional<PresetDiagnostic> error = savePreset(file, onePose);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->file, file.string());
    EXPECT_EQ(error->path, "motion.keyposes");
    EXPECT_EQ(error->message,
              "not saved, because the preset would not load: expected at least 2 key poses, "
              "found 1");

    Preset tooFine = twoPosePreset("x");
    tooFine.motion.subdivision.levels = kMaxLevels + 1;
    const std::optional<PresetDiagnostic> levels = savePreset(file, tooFine);
    ASSERT_TRUE(levels.has_value());
    EXPECT_EQ(levels->path, "motion.levels");
    EXPECT_EQ(levels->message,
              "not saved, because the preset would not load: expected an integer from 0 to 8, "
              "found the number 9");

    Preset badS = twoPosePreset("x");
    badS.motion.subdivision = {Scheme::JSpline, 4, std::numeric_limits<double>::quiet_NaN()};
    const std::optional<PresetDiagnostic> s = savePreset(file, badS);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->path, "motion.s");
    EXPECT_TRUE(contains(s->message, "expected a number from -1.5 to 4, found null")) << s->message;

    Preset notFinite = twoPosePreset("x");
    notFinite.motion.keyPoses[0].position.y = std::numeric_limits<double>::quiet_NaN();
    const std::optional<PresetDiagnostic> nan = savePreset(file, notFinite);
    ASSERT_TRUE(nan.has_value());
    EXPECT_EQ(nan->path, "motion.keyposes[0].position[1]");
    EXPECT_TRUE(contains(nan->message, "not saved")) << nan->message;

    EXPECT_EQ(readText(file), "old content");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SavingToAFolderPathIsAnError) {
    const fs::path file = dir_ / "";
    expectFileError(savePreset(file, twoPosePreset("x")), file, {"not saved", "names a folder"});
    EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(PresetFile, SaveWithABareFileNameWritesIntoTheCurrentFolder) {
    const fs::path previous = fs::current_path();
    fs::current_path(dir_);
    const std::optional<PresetDiagnostic> error = savePreset("bare.json", twoPosePreset("x"));
    fs::current_path(previous);
    EXPECT_FALSE(error.has_value()) << error->toString();
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"bare.json"});
}

TEST_F(PresetFile, SaveWorksForTheLongestFileName) {
    // 255 bytes, the usual limit; the temporary name must not exceed it.
    const std::string name = std::string(250, 'a') + ".json";
    ASSERT_FALSE(savePreset(dir_ / name, twoPosePreset("x")).has_value());
    EXPECT_EQ(entries(dir_), std::vector<std::string>{name});
}
