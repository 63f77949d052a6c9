// The document (ui/document.cpp), the editor's plain logic without ImGui frames: history and dirty
// state, key-pose operations, loading and saving.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "document.h"
#include "support/ui_support.h"

using namespace motionlab;
using motionlab::test::scratch;
namespace fs = std::filesystem;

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

TEST(Document, AnEditThatWouldMakeThePresetInvalidIsUndoneAndSaysWhy) {
    ui::Document doc;
    const Preset start = doc.preset();
    const long revision = doc.revision();
    // A NaN typed into a position field: the preset's rules (validate) refuse it.
    EXPECT_FALSE(doc.apply("Move", [](Preset& p) {
        p.motion.keyPoses[1].position.y = std::numeric_limits<double>::quiet_NaN();
    }));
    EXPECT_TRUE(ui::samePreset(doc.preset(), start));
    EXPECT_EQ(doc.revision(), revision);
    EXPECT_FALSE(doc.canUndo());
    EXPECT_FALSE(doc.dirty());
    const std::optional<PresetDiagnostic> why = doc.takeRejection();
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->path, "motion.keyposes[1].position[1]");
    EXPECT_EQ(why->message, "expected a number from -1e+06 to 1e+06, found nan");
    EXPECT_FALSE(doc.takeRejection().has_value());  // said once

    // A level out of range, and a bug world's parameter out of range, the same way.
    EXPECT_FALSE(doc.apply("Levels", [](Preset& p) { p.motion.subdivision.levels = 9; }));
    EXPECT_EQ(doc.takeRejection()->path, "motion.levels");
    EXPECT_FALSE(doc.apply("Bugs", [](Preset& p) {
        p.bugs.emplace();
        p.bugs->physics.repulsionRadius = -1.0;
    }));
    EXPECT_EQ(doc.takeRejection()->path, "bugs.physics.repulsion_radius");
    EXPECT_FALSE(doc.preset().bugs.has_value());

    // A valid edit goes through and leaves no rejection.
    EXPECT_TRUE(doc.apply("Move", [](Preset& p) { p.motion.keyPoses[1].position.y = 2.0; }));
    EXPECT_FALSE(doc.takeRejection().has_value());
}
