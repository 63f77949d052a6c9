// The editor's plain logic without ImGui frames: document history and dirty state, key-pose
// operations, replay scripts, the file browser's listing, settings and the autosave.
#include <gtest/gtest.h>
#include <imgui.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app_settings.h"
#include "document.h"
#include "file_browser.h"
#include "keys.h"
#include "replay.h"

using namespace motionlab;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() /
                       ("motionlab-doc-test-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

}  // namespace

TEST(Document, EditsAreUndoStepsAndCleanAgainAtTheSavedState) {
    ui::Document doc;
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(doc.title(), "untitled");
    EXPECT_TRUE(doc.apply("Move", [](Preset& p) { p.motion.keyPoses[0].position.x = 5.0; }));
    EXPECT_TRUE(doc.dirty());
    EXPECT_EQ(doc.title(), "untitled *");
    EXPECT_FALSE(doc.apply("Nothing", [](Preset&) {}));  // no change, no step
    EXPECT_EQ(doc.undoLabel(), "Move");
    EXPECT_TRUE(doc.undo());
    EXPECT_FALSE(doc.dirty());
    EXPECT_TRUE(doc.redo());
    EXPECT_EQ(doc.motion().keyPoses[0].position.x, 5.0);
    // A new edit after undo drops the redo branch.
    doc.undo();
    doc.apply("Other", [](Preset& p) { p.motion.keyPoses[0].position.y = 1.0; });
    EXPECT_FALSE(doc.canRedo());
}

TEST(Document, CancelEditRestoresAndOpenEditsBlockUndo) {
    ui::Document doc;
    const Preset start = doc.preset();
    doc.beginEdit();
    doc.mutablePreset().motion.keyPoses[1].position.z = 9.0;
    EXPECT_FALSE(doc.undo());  // not in the middle of an edit
    doc.cancelEdit();
    EXPECT_TRUE(ui::samePreset(doc.preset(), start));
    EXPECT_FALSE(doc.canUndo());
}

TEST(Document, KeyPoseOperationsRefuseInvalidIndices) {
    ui::Document doc;
    EXPECT_FALSE(doc.remove(0));  // two key poses is the minimum
    EXPECT_FALSE(doc.duplicate(7));
    EXPECT_FALSE(doc.move(0, -1));
    EXPECT_FALSE(doc.insertBetween(1));  // the last of an open motion has no next
    EXPECT_TRUE(doc.insertBetween(0));
    EXPECT_EQ(doc.motion().keyPoses.size(), 3u);
    EXPECT_FALSE(doc.canRedo());
    doc.apply("Close", [](Preset& p) { p.motion.closed = true; });
    EXPECT_TRUE(doc.insertBetween(2));  // closed: between the last and the first
    EXPECT_EQ(doc.motion().keyPoses.size(), 4u);
}

TEST(Document, LoadFailureLeavesEverythingAndSaveAsSetsThePath) {
    const fs::path dir = scratch("load");
    ui::Document doc;
    doc.apply("Edit", [](Preset& p) { p.name = "mine"; });
    EXPECT_TRUE(doc.load(dir / "missing.json").has_value());
    EXPECT_EQ(doc.preset().name, "mine");
    EXPECT_TRUE(doc.dirty());
    EXPECT_FALSE(doc.hasPath());
    EXPECT_TRUE(doc.save().has_value());  // no path yet
    EXPECT_FALSE(doc.saveAs(dir / "mine.json").has_value());
    EXPECT_EQ(doc.path(), dir / "mine.json");
    EXPECT_FALSE(doc.dirty());
    ui::Document other;
    EXPECT_FALSE(other.load(dir / "mine.json").has_value());
    EXPECT_TRUE(ui::samePreset(other.preset(), doc.preset()));
    fs::remove_all(dir);
}

TEST(Replay, ExpandsRepeatsAndGlides) {
    std::string error;
    const auto script = ui::parseReplay(R"({"format":"motionlab-replay","version":1,"frames":[
        {"mouse":[100,100]},
        {"repeat":4,"mouse":[140,60],"glide":true,"buttons":["left"]},
        {"keys":["ctrl","s"],"wheel":1},
        {"text":"1.5"}]})",
                                        "script.json", error);
    ASSERT_TRUE(script) << error;
    ASSERT_EQ(script->frames.size(), 7u);
    EXPECT_EQ(script->frames[0].mouse, glm::vec2(100, 100));
    EXPECT_EQ(script->frames[1].mouse, glm::vec2(110, 90));
    EXPECT_EQ(script->frames[4].mouse, glm::vec2(140, 60));
    EXPECT_TRUE(script->frames[2].buttons[0]);
    EXPECT_EQ(script->frames[5].mouse, glm::vec2(140, 60));  // the mouse stays
    EXPECT_FALSE(script->frames[5].buttons[0]);              // buttons do not
    EXPECT_EQ(script->frames[5].keys, (std::vector<int>{ui::key::LeftControl, ui::key::S}));
    EXPECT_EQ(script->frames[5].wheel, 1.0f);
    EXPECT_EQ(script->frames[6].text, "1.5");
}

TEST(Replay, ErrorsNameTheFileAndTheField) {
    std::string error;
    EXPECT_FALSE(ui::parseReplay(
        R"({"format":"motionlab-replay","version":1,"frames":[{},{"keys":["hyper"]}]})", "s.json",
        error));
    EXPECT_EQ(error, "s.json: frames[1].keys: unknown key \"hyper\"");
    EXPECT_FALSE(ui::parseReplay(
        R"({"format":"motionlab-replay","version":1,"frames":[{"mouse":[1]}]})", "s.json", error));
    EXPECT_EQ(error, "s.json: frames[0].mouse: expected [x, y] in window pixels");
    EXPECT_FALSE(ui::parseReplay(R"({"format":"other","version":1,"frames":[]})", "s.json", error));
    EXPECT_EQ(error, "s.json: format: expected \"motionlab-replay\"");
    EXPECT_FALSE(ui::parseReplay("{", "s.json", error));
    EXPECT_NE(error.find("s.json"), std::string::npos);
    EXPECT_FALSE(ui::loadReplay("/nonexistent/script.json", error));
    EXPECT_EQ(error, "/nonexistent/script.json: cannot be read");
}

TEST(Replay, AppliesTheStateToImGuiIo) {
    ImGuiContext* context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    ui::ReplayFrame f;
    f.mouse = glm::vec2(12, 34);
    f.buttons[2] = true;
    f.keys = {ui::key::LeftShift, ui::key::G};
    ui::applyReplayFrame(f, io);
    EXPECT_EQ(io.MousePos.x, 12.0f);
    EXPECT_TRUE(io.MouseDown[2]);
    EXPECT_TRUE(io.KeysDown[ui::key::G]);
    EXPECT_TRUE(io.KeyShift);
    EXPECT_FALSE(io.KeyCtrl);
    ui::applyReplayFrame(ui::ReplayFrame{}, io);
    EXPECT_FALSE(io.KeysDown[ui::key::G]);
    EXPECT_LT(io.MousePos.x, -1e30f);
    ImGui::DestroyContext(context);
}

TEST(FileBrowser, ListsFoldersThenPresetsAndAddsTheExtensionOnSave) {
    const fs::path dir = scratch("browser");
    fs::create_directories(dir / "zeta");
    fs::create_directories(dir / "alpha");
    std::ofstream(dir / "b.json") << "{}";
    std::ofstream(dir / "a.json") << "{}";
    std::ofstream(dir / "notes.txt") << "x";
    std::ofstream(dir / ".hidden.json") << "{}";
    ui::FileBrowser browser;
    browser.show(ui::FileBrowser::Mode::Save, dir, "motion");
    std::vector<std::string> names;
    for (const auto& e : browser.entries())
        names.push_back((e.folder ? "/" : "") + e.name);
    EXPECT_EQ(names, (std::vector<std::string>{"/alpha", "/zeta", "a.json", "b.json"}));
    EXPECT_EQ(browser.chosenPath(), dir / "motion.json");
    browser.enter("alpha");
    EXPECT_EQ(browser.folder(), dir / "alpha");
    EXPECT_TRUE(browser.entries().empty());
    browser.up();
    EXPECT_EQ(browser.folder(), dir);
    // A missing start folder falls back to its nearest existing parent.
    browser.show(ui::FileBrowser::Mode::Open, dir / "gone" / "deeper");
    EXPECT_EQ(browser.folder(), dir);
    fs::remove_all(dir);
}

TEST(AppSettings, RecentFilesRoundTripWithoutDuplicates) {
    const fs::path dir = scratch("settings");
    ui::AppSettings s;
    for (int i = 0; i < 12; ++i)
        s.noteRecent(dir / ("f" + std::to_string(i) + ".json"));
    s.noteRecent(dir / "f5.json");
    ASSERT_EQ(s.recentFiles.size(), ui::AppSettings::kMaxRecent);
    EXPECT_EQ(s.recentFiles.front(), dir / "f5.json");
    EXPECT_FALSE(s.save(dir / "settings.json").has_value());
    const ui::AppSettings loaded = ui::AppSettings::load(dir / "settings.json");
    EXPECT_EQ(loaded.recentFiles, s.recentFiles);
    // A broken settings file is ignored, not an error.
    std::ofstream(dir / "broken.json") << "{ not json";
    EXPECT_TRUE(ui::AppSettings::load(dir / "broken.json").recentFiles.empty());
    fs::remove_all(dir);
}

TEST(AppSettings, XdgFoldersFollowTheEnvironment) {
    ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-config-test", 1);
    ::setenv("XDG_STATE_HOME", "/tmp/xdg-state-test", 1);
    EXPECT_EQ(ui::configFolder(), fs::path("/tmp/xdg-config-test/motionlab"));
    EXPECT_EQ(ui::stateFolder(), fs::path("/tmp/xdg-state-test/motionlab"));
    ::setenv("XDG_CONFIG_HOME", "relative/is/ignored", 1);
    ::setenv("HOME", "/home/someone", 1);
    EXPECT_EQ(ui::configFolder(), fs::path("/home/someone/.config/motionlab"));
}

TEST(Document, AddStartsAMotionWhenThereAreNoKeyPoses) {
    ui::Document doc;
    Preset empty;
    empty.name = "bugs only";
    doc.reset(empty);
    EXPECT_TRUE(doc.addAfter(-1));
    EXPECT_EQ(doc.motion().keyPoses.size(), 2u);
    EXPECT_EQ(doc.selected(), 0);
    EXPECT_EQ(doc.undoLabel(), "Add a motion");
}
