// Preset files (preset/file.cpp): loading with an error for every kind of file that is not a
// preset, and the atomic save that leaves the old file or the new one and no temporary file.
// [SECTION] Helpers
// [SECTION] Loading
// [SECTION] Atomic save
#include <gtest/gtest.h>

#include <sys/stat.h>  // mkfifo, lstat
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

// [SECTION] Saving through symbolic links

namespace {

// The owner and group of file (not following a link).
std::pair<uid_t, gid_t> ownerOf(const fs::path& file) {
    struct stat s {};
    EXPECT_EQ(::lstat(file.c_str(), &s), 0) << file;
    return {s.st_uid, s.st_gid};
}

}  // namespace

TEST_F(PresetFile, SavingThroughALinkReplacesTheTargetAndKeepsTheLink) {
    fs::create_directory(dir_ / "real");
    const fs::path target = dir_ / "real" / "motion.json", link = dir_ / "link.json";
    writeText(target, "old content");
    const fs::perms mode = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read;
    fs::permissions(target, mode);
    fs::create_symlink("real/motion.json", link);
    ASSERT_FALSE(savePreset(link, twoPosePreset("new")).has_value());
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(fs::read_symlink(link), "real/motion.json");
    EXPECT_EQ(readText(target), serializePreset(twoPosePreset("new")));
    EXPECT_EQ(fs::status(target).permissions(), mode);
    // The temporary file was made next to the target and is gone.
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"link.json", "real"}));
    EXPECT_EQ(entries(dir_ / "real"), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, SaveKeepsTheOwnerOfTheReplacedFileAlsoThroughALink) {
    // Only root may give a file to another user, so only root can set this up; CI runs as root.
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to give the target to another user";
    constexpr uid_t kUser = 12345;
    constexpr gid_t kGroup = 12346;
    const fs::path file = dir_ / "motion.json", link = dir_ / "link.json";
    writeText(file, "old content");
    ASSERT_EQ(::chown(file.c_str(), kUser, kGroup), 0);
    fs::create_symlink(file, link);
    ASSERT_FALSE(savePreset(file, twoPosePreset("direct")).has_value());
    EXPECT_EQ(ownerOf(file), std::make_pair(kUser, kGroup));
    ASSERT_FALSE(savePreset(link, twoPosePreset("linked")).has_value());
    EXPECT_EQ(readText(file), serializePreset(twoPosePreset("linked")));
    EXPECT_EQ(ownerOf(file), std::make_pair(kUser, kGroup));
    EXPECT_EQ(ownerOf(link), std::make_pair(uid_t{0}, gid_t{0}));
    // A new file belongs to whoever saves it.
    ASSERT_FALSE(savePreset(dir_ / "new.json", twoPosePreset("new")).has_value());
    EXPECT_EQ(ownerOf(dir_ / "new.json"), std::make_pair(uid_t{0}, ::getegid()));
}

TEST_F(PresetFile, SavingThroughAChainOfRelativeAndAbsoluteLinksReplacesTheLastTarget) {
    // a.json -> b.json (relative) -> <dir>/sub/c.json (absolute) -> ../real/motion.json (relative
    // to sub, the folder of c.json).
    fs::create_directory(dir_ / "sub");
    fs::create_directory(dir_ / "real");
    const fs::path target = dir_ / "real" / "motion.json";
    writeText(target, "old content");
    fs::create_symlink("b.json", dir_ / "a.json");
    fs::create_symlink(dir_ / "sub" / "c.json", dir_ / "b.json");
    fs::create_symlink("../real/motion.json", dir_ / "sub" / "c.json");
    ASSERT_FALSE(savePreset(dir_ / "a.json", twoPosePreset("chain")).has_value());
    EXPECT_EQ(readText(target), serializePreset(twoPosePreset("chain")));
    for (const fs::path& link : {dir_ / "a.json", dir_ / "b.json", dir_ / "sub" / "c.json"})
        EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link))) << link;
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"a.json", "b.json", "real", "sub"}));
    EXPECT_EQ(entries(dir_ / "sub"), std::vector<std::string>{"c.json"});
    EXPECT_EQ(entries(dir_ / "real"), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, ARelativeLinkIsResolvedFromItsFolderAsTheSystemFindsIt) {
    // alias -> deep/inner, and inner/motion.json -> ../target.json: the system finds
    // deep/target.json, while reading "alias/../target.json" as text would give target.json.
    fs::create_directories(dir_ / "deep" / "inner");
    fs::create_symlink("deep/inner", dir_ / "alias");
    writeText(dir_ / "deep" / "target.json", "old content");
    fs::create_symlink("../target.json", dir_ / "deep" / "inner" / "motion.json");
    const fs::path previous = fs::current_path();
    fs::current_path(dir_);
    const std::optional<PresetDiagnostic> error =
        savePreset("alias/motion.json", twoPosePreset("relative"));
    fs::current_path(previous);
    ASSERT_FALSE(error.has_value()) << error->toString();
    EXPECT_EQ(readText(dir_ / "deep" / "target.json"), serializePreset(twoPosePreset("relative")));
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"alias", "deep"}));
    EXPECT_EQ(entries(dir_ / "deep"), (std::vector<std::string>{"inner", "target.json"}));
}

TEST_F(PresetFile, SavingThroughADanglingLinkCreatesItsTarget) {
    const fs::path link = dir_ / "link.json";
    fs::create_symlink("new.json", link);
    ASSERT_FALSE(savePreset(link, twoPosePreset("new")).has_value());
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(readText(dir_ / "new.json"), serializePreset(twoPosePreset("new")));
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"link.json", "new.json"}));

    // A target in a missing folder is not created, nor is its folder.
    const fs::path far = dir_ / "far.json";
    fs::create_symlink("missing/new.json", far);
    expectFileError(savePreset(far, twoPosePreset("x")), far,
                    {"not saved: the folder " + (dir_ / "missing").string() + " does not exist",
                     "(saving to the link's target " + (dir_ / "missing/new.json").string() + ")"});
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"far.json", "link.json", "new.json"}));
}

TEST_F(PresetFile, SavingThroughALoopOfLinksIsAnError) {
    const fs::path a = dir_ / "a.json", b = dir_ / "b.json";
    fs::create_symlink("b.json", a);
    fs::create_symlink("a.json", b);
    const std::optional<PresetDiagnostic> error = savePreset(a, twoPosePreset("x"));
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->toString(),
              a.string() + ": not saved: more than 40 symbolic links in a row (a loop?)");
    EXPECT_EQ(fs::read_symlink(a), "b.json");
    EXPECT_EQ(fs::read_symlink(b), "a.json");
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"a.json", "b.json"}));
}

TEST_F(PresetFile, AFailedSaveThroughALinkLeavesTheTargetAndTheLinkIntact) {
    // The link's folder is writable, the target's is not: the temporary file belongs next to
    // the target, so the save fails there.
    const fs::path folder = dir_ / "read-only", target = folder / "motion.json";
    const fs::path link = dir_ / "link.json";
    fs::create_directory(folder);
    writeText(target, "old content");
    fs::create_symlink("read-only/motion.json", link);
    giveToNobody(folder);
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string message = runUnprivileged([&] {
        const std::optional<PresetDiagnostic> error = savePreset(link, twoPosePreset("x"));
        return error ? error->toString() : std::string("saved");
    });
    fs::permissions(folder, fs::perms::owner_all);
    EXPECT_EQ(message, link.string() +
                           ": not saved: cannot create a temporary file in the folder: "
                           "Permission denied (saving to the link's target " +
                           target.string() + ")");
    EXPECT_EQ(readText(target), "old content");
    EXPECT_EQ(fs::read_symlink(link), "read-only/motion.json");
    EXPECT_EQ(entries(dir_), (std::vector<std::string>{"link.json", "read-only"}));
    EXPECT_EQ(entries(folder), std::vector<std::string>{"motion.json"});
}

TEST_F(PresetFile, ALinkToAFifoIsNotReplaced) {
    const fs::path fifo = dir_ / "pipe", link = dir_ / "link.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::create_symlink("pipe", link);
    expectFileError(savePreset(link, twoPosePreset("x")), link,
                    {"not saved: the file exists and is not a regular file"});
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
}

// [SECTION] Reading a stream

namespace {

// A temporary file holding text, read from its start: a stream as standard input would be.
struct TextStream {
    explicit TextStream(std::string_view text) : file(std::tmpfile()) {
        std::fwrite(text.data(), 1, text.size(), file);
        std::rewind(file);
    }
    ~TextStream() { std::fclose(file); }
    std::FILE* file;
};

}  // namespace

TEST_F(PresetFile, AStreamLoadsAsAFileWithItsLabelInMessages) {
    const std::string text = serializePreset(twoPosePreset("streamed"));
    TextStream stream(text);
    const PresetLoadResult r = loadPreset(stream.file, "<stdin>");
    ASSERT_TRUE(r.ok()) << r.error->toString();
    expectBitExact(twoPosePreset("streamed"), *r.preset);

    TextStream bad(withFirstKeyPose("[0, 0, \"z\"]", "[0, 0, 0, 1]"));
    const PresetLoadResult b = loadPreset(bad.file, "<stdin>");
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error->toString(),
              "<stdin>: motion.keyposes[0].position[2]: expected a number, found the string \"z\"");

    TextStream empty(" \n");
    const PresetLoadResult e = loadPreset(empty.file, "<stdin>");
    ASSERT_FALSE(e.ok());
    EXPECT_EQ(e.error->toString(),
              "<stdin>: the input is empty; expected a motionlab preset (a JSON object)");
}

TEST_F(PresetFile, AStreamOfExactlyTheLimitIsReadAndOneByteMoreIsRefused) {
    constexpr std::size_t kLimit = std::size_t{64} << 20;
    // 64 MiB of zero bytes in a file: read to the end, so the parser sees (and rejects) them.
    std::FILE* exact = std::tmpfile();
    ASSERT_EQ(::ftruncate(::fileno(exact), static_cast<off_t>(kLimit)), 0);
    const PresetLoadResult r = loadPreset(exact, "<stdin>");
    std::fclose(exact);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(contains(r.error->message, "malformed JSON at line 1, column 1"))
        << r.error->message;

    // One byte more through a pipe, whose length is not known in advance: a child writes it,
    // and the reader refuses it once it has read one byte past the limit.
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        const std::string chunk(std::size_t{1} << 16, ' ');
        for (std::size_t left = kLimit + 1; left > 0;) {
            const ssize_t n = ::write(fds[1], chunk.data(), std::min(left, chunk.size()));
            if (n <= 0) break;
            left -= static_cast<std::size_t>(n);
        }
        ::_exit(0);
    }
    ::close(fds[1]);
    std::FILE* in = ::fdopen(fds[0], "rb");
    const PresetLoadResult big = loadPreset(in, "<stdin>");
    std::fclose(in);
    ::waitpid(pid, nullptr, 0);
    ASSERT_FALSE(big.ok());
    EXPECT_EQ(big.error->toString(), "<stdin>: is larger than 64 MiB, too large for a preset");
}
