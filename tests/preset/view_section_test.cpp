// The "view" section of a preset (preset/view.h, preset/view_section.cpp): every field read and
// written back bit-exact, its absence changing no byte of a preset, and every error with its
// JSON path and range.
// [SECTION] Round trip
// [SECTION] Bad input
// [SECTION] validate(ViewSpec)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "preset/preset.h"
#include "support/preset_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace fs = std::filesystem;

namespace {

// A valid two-pose preset with the given view section text.
std::string withView(const std::string& view) {
    return R"({"format": "motionlab-preset", "version": 1, "name": "t", "motion": {"keyposes": [
        {"position": [0, 0, 0], "rotation": [0, 0, 0, 1]},
        {"position": [1, 0, 0], "rotation": [0, 0, 0, 1]}]}, "view": )" +
           view + "}";
}

Preset twoPoses() {
    Preset preset;
    preset.name = "view";
    preset.motion.keyPoses = {KeyPose{}, KeyPose{Vec3(1.0, 2.0, 3.0), Quat(0.0, 0.0, 1.0, 0.0)}};
    return preset;
}

// Every field away from its default.
ViewSpec everyField() {
    ViewSpec view;
    view.tracedPoints = std::vector<Vec3>{Vec3(0.1, -0.2, 1.0 / 3.0), Vec3(-0.0, 1000.0, -1000.0)};
    view.ghosts = 64;
    view.screwAxes = ScrewAxesShown::All;
    view.rawHelices = false;
    view.smoothHelices = true;
    view.grid = false;
    view.frames = false;
    view.labels = false;
    view.object = false;
    view.smoothPath = false;
    view.rawPath = true;
    view.objectScale = 0.25;
    view.camera = ViewCamera{Vec3(1.5, -2.0, 1e7), 123.456, -3.0, -1.5607963267948966, true};
    return view;
}

}  // namespace

// [SECTION] Round trip

TEST(PresetView, EveryFieldRoundTripsBitExactAndTheSecondSaveIsTheSameText) {
    Preset preset = twoPoses();
    preset.view = everyField();
    const std::string text = serializePreset(preset);
    const PresetLoadResult r = parse(text);
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_TRUE(r.preset->view.has_value());
    EXPECT_EQ(*r.preset->view, *preset.view);  // == on doubles: every value exact
    EXPECT_TRUE(sameBits(r.preset->view->tracedPoints->at(1).x, -0.0));
    EXPECT_EQ(serializePreset(*r.preset), text);
}

TEST(PresetView, IsWrittenAfterTheOtherSectionsInTheDocumentedOrder) {
    Preset preset = twoPoses();
    preset.view = everyField();
    const std::string text = serializePreset(preset);
    const std::string expected = R"(  "view": {
    "traced_points": [
      [0.1, -0.2, 0.3333333333333333],
      [-0.0, 1000.0, -1000.0]
    ],
    "ghosts": 64,
    "screw_axes": "all",
    "raw_helices": false,
    "smooth_helices": true,
    "grid": false,
    "frames": false,
    "labels": false,
    "object": false,
    "smooth_path": false,
    "raw_path": true,
    "object_scale": 0.25,
    "camera": {
      "target": [1.5, -2.0, 10000000.0],
      "distance": 123.456,
      "yaw": -3.0,
      "pitch": -1.5607963267948965,
      "orthographic": true
    }
  }
}
)";
    ASSERT_GE(text.size(), expected.size());
    EXPECT_EQ(text.substr(text.size() - expected.size()), expected) << text;
    EXPECT_LT(text.find("\"motion\""), text.find("\"view\": {"));
}

TEST(PresetView, AnEmptySectionReadsAsTheDefaultsAndTheOptionalFieldsStayAbsent) {
    const PresetLoadResult r = parse(withView("{}"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_TRUE(r.preset->view.has_value());
    EXPECT_EQ(*r.preset->view, ViewSpec{});
    EXPECT_FALSE(r.preset->view->tracedPoints.has_value());
    EXPECT_FALSE(r.preset->view->objectScale.has_value());
    EXPECT_FALSE(r.preset->view->camera.has_value());
    // Written back, only the fields with defaults appear.
    const std::string text = serializePreset(*r.preset);
    EXPECT_FALSE(contains(text, "traced_points")) << text;
    EXPECT_FALSE(contains(text, "camera")) << text;
    EXPECT_TRUE(contains(text, "\"ghosts\": 8")) << text;
}

TEST(PresetView, NoTracedPointsIsAnEmptyListNotTheDefault) {
    const PresetLoadResult r = parse(withView(R"({"traced_points": []})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_TRUE(r.preset->view->tracedPoints.has_value());
    EXPECT_TRUE(r.preset->view->tracedPoints->empty());
    EXPECT_TRUE(contains(serializePreset(*r.preset), "\"traced_points\": []"));
}

TEST(PresetView, ACameraWithoutOrthographicIsPerspective) {
    const PresetLoadResult r = parse(
        withView(R"({"camera": {"target": [1, 2, 3], "distance": 5, "yaw": 0.5, "pitch": 0.25}})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    const ViewCamera& camera = r.preset->view->camera.value();
    EXPECT_EQ(camera.target, Vec3(1.0, 2.0, 3.0));
    EXPECT_EQ(camera.distance, 5.0);
    EXPECT_EQ(camera.yaw, 0.5);
    EXPECT_EQ(camera.pitch, 0.25);
    EXPECT_FALSE(camera.orthographic);
}

TEST(PresetView, EveryShippedPresetHasNoViewAndSavesByteForByte) {
    int count = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(kPresetFolder)) {
        if (e.path().extension() != ".json") continue;
        const PresetLoadResult r = loadPreset(e.path());
        ASSERT_TRUE(r.ok()) << r.error->toString();
        EXPECT_FALSE(r.preset->view.has_value()) << e.path();
        EXPECT_EQ(serializePreset(*r.preset), readText(e.path())) << e.path();
        // With a view added and removed again, the text is the file's.
        Preset withAView = *r.preset;
        withAView.view = everyField();
        const PresetLoadResult back = parse(serializePreset(withAView));
        ASSERT_TRUE(back.ok()) << back.error->toString();
        Preset without = *back.preset;
        without.view.reset();
        EXPECT_EQ(serializePreset(without), readText(e.path())) << e.path();
        ++count;
    }
    EXPECT_GE(count, 12);
}

TEST(PresetView, AViewAloneIsNotADocument) {
    const PresetLoadResult r =
        parse(R"({"format": "motionlab-preset", "version": 1, "view": {"ghosts": 3}})");
    expectError(r, "motion", {"missing field", "a \"motion\" section, a \"bugs\" section"});
    Preset preset;
    preset.view = ViewSpec{};
    const std::optional<PresetDiagnostic> error = validate(preset, "x.json");
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->path, "motion");
}

TEST(PresetView, ABugWorldMayHaveAView) {
    Preset preset;
    // emplace(), not "= BugWorldSpec{}": GCC 12 warns falsely on the move at -O2 under ASan.
    preset.bugs.emplace();
    preset.view = everyField();
    const PresetLoadResult r = parse(serializePreset(preset));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    EXPECT_FALSE(r.preset->hasMotion());
    EXPECT_EQ(r.preset->view, preset.view);
}

// [SECTION] Bad input

TEST(PresetView, EveryBadFieldIsAnErrorWithItsPathAndRange) {
    const struct {
        const char* view;
        const char* path;
        const char* message;
    } cases[] = {
        {R"([])", "view", "expected an object, found an empty array"},
        {R"({"ghosts": 65})", "view.ghosts",
         "expected an integer from 0 to 64, found the number 65"},
        {R"({"ghosts": -1})", "view.ghosts",
         "expected an integer from 0 to 64, found the number -1"},
        {R"({"ghosts": 2.5})", "view.ghosts",
         "expected an integer from 0 to 64, found the number 2.5"},
        {R"({"screw_axes": "All"})", "view.screw_axes",
         "expected \"none\", \"selected\" or \"all\", found \"All\""},
        {R"({"grid": 1})", "view.grid", "expected a boolean (true or false), found the number 1"},
        {R"({"raw_helices": "yes"})", "view.raw_helices", "expected a boolean"},
        {R"({"traced_points": {}})", "view.traced_points", "expected an array, found an object"},
        {R"({"traced_points": [[0, 0]]})", "view.traced_points[0]",
         "expected an array of 3 numbers [x, y, z], found an array of 2 elements"},
        {R"({"traced_points": [[0, 0, 0], [0, 1e308, 0]]})", "view.traced_points[1][1]",
         "expected a number from -1000 to 1000, found the number 1e+308"},
        {R"({"object_scale": 0})", "view.object_scale",
         "expected a number from 0.001 to 1000, found the number 0"},
        {R"({"camera": {"distance": 5, "yaw": 0, "pitch": 0}})", "view.camera.target",
         "missing field; expected an array of 3 numbers [x, y, z]"},
        {R"({"camera": {"target": [0, 0, 1e8], "distance": 5, "yaw": 0, "pitch": 0}})",
         "view.camera.target[2]",
         "expected a number from -1e+07 to 1e+07, found the number 100000000.0"},
        {R"({"camera": {"target": [0, 0, 0], "distance": 0, "yaw": 0, "pitch": 0}})",
         "view.camera.distance", "expected a number from 0.001 to 1e+06, found the number 0"},
        {R"({"camera": {"target": [0, 0, 0], "distance": 1, "yaw": 1e7, "pitch": 0}})",
         "view.camera.yaw", "expected a number from -1e+06 to 1e+06, found the number 10000000.0"},
        {R"({"camera": {"target": [0, 0, 0], "distance": 1, "yaw": 0, "pitch": 1.6}})",
         "view.camera.pitch",
         "expected a number from -1.5607963267948965 to 1.5607963267948965, found the number 1.6"},
        {R"({"camera": {"target": [0, 0, 0], "distance": 1, "yaw": 0, "pitch": 0, "orthographic": 0}})",
         "view.camera.orthographic", "expected a boolean"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.view);
        expectError(parse(withView(c.view)), c.path, {c.message});
    }
}

TEST(PresetView, MoreThanTheMostTracedPointsIsAnError) {
    std::string points = "[";
    for (std::size_t i = 0; i <= view_limits::kMaxTracedPoints; ++i)
        points += std::string(i ? ", " : "") + "[0, 0, 0]";
    points += "]";
    expectError(parse(withView(R"({"traced_points": )" + points + "}")), "view.traced_points",
                {"expected at most 64 traced points, found 65"});
}

TEST(PresetView, UnknownFieldsAreWarningsThatNameThem) {
    const PresetLoadResult r =
        parse(withView(R"({"ghost": 3, "camera": {"target": [0, 0, 0], "distance": 1,
                                         "yaw": 0, "pitch": 0, "fov": 30}})"));
    ASSERT_TRUE(r.ok()) << r.error->toString();
    ASSERT_EQ(r.warnings.size(), 2u);
    // The camera is read (and warns) before its section's own unknown fields are listed.
    EXPECT_EQ(r.warnings[0].path, "view.camera.fov");
    EXPECT_EQ(r.warnings[1].path, "view.ghost");
    EXPECT_EQ(r.preset->view->ghosts, 8);
}

TEST(PresetView, AnInvalidViewIsNotSaved) {
    Preset preset = twoPoses();
    preset.view = ViewSpec{};
    preset.view->ghosts = 65;
    const fs::path file =
        fs::temp_directory_path() / ("motionlab-view-test-" + std::to_string(::getpid()) + ".json");
    const std::optional<PresetDiagnostic> error = savePreset(file, preset);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->path, "view.ghosts");
    EXPECT_FALSE(fs::exists(file));
}

// [SECTION] validate(ViewSpec)

TEST(ViewSpec, TheDefaultsAndEveryFieldAtItsLimitsAreValid) {
    EXPECT_FALSE(validate(ViewSpec{}).has_value());
    EXPECT_FALSE(validate(everyField()).has_value());
    ViewSpec view;
    view.tracedPoints = std::vector<Vec3>(view_limits::kMaxTracedPoints, Vec3(-1000.0));
    view.ghosts = 0;
    view.objectScale = view_limits::kMaxObjectScale;
    view.camera = ViewCamera{Vec3(-1e7), 1e6, 1e6, 1.5607963267948966, false};
    EXPECT_FALSE(validate(view).has_value());
}

TEST(ViewSpec, TheFirstProblemNamesItsFieldAndTheRange) {
    const auto expectField = [](const ViewSpec& view, const std::string& text) {
        const std::optional<FieldError> error = validate(view);
        ASSERT_TRUE(error.has_value()) << text;
        EXPECT_EQ(error->toString(), text);
    };
    ViewSpec view;
    view.tracedPoints = std::vector<Vec3>{Vec3(0.0), Vec3(0.0, 0.0, std::nan(""))};
    expectField(view, "traced_points[1][2]: expected a number from -1000 to 1000, found nan");
    view.tracedPoints = std::vector<Vec3>(65, Vec3(0.0));
    expectField(view, "traced_points: expected at most 64 traced points, found 65");
    view = ViewSpec{};
    view.ghosts = 100;
    expectField(view, "ghosts: expected an integer from 0 to 64, found 100");
    view = ViewSpec{};
    view.screwAxes = static_cast<ScrewAxesShown>(7);
    expectField(view,
                "screw_axes: unknown screw axes (value 7); expected \"none\", \"selected\" or "
                "\"all\"");
    view = ViewSpec{};
    view.objectScale = std::numeric_limits<double>::infinity();
    expectField(view, "object_scale: expected a number from 0.001 to 1000, found inf");
    view = ViewSpec{};
    view.camera = ViewCamera{};
    view.camera->target.y = -1e300;
    expectField(view, "camera.target[1]: expected a number from -1e+07 to 1e+07, found -1e+300");
    view.camera = ViewCamera{};
    view.camera->distance = 0.0;
    expectField(view, "camera.distance: expected a number from 0.001 to 1e+06, found 0");
    view.camera = ViewCamera{};
    view.camera->pitch = std::nan("");
    expectField(view,
                "camera.pitch: expected a number from -1.5607963267948965 to 1.5607963267948965, "
                "found nan");
}

TEST(ViewSpec, ValidatePresetNamesTheViewSection) {
    Preset preset = twoPoses();
    preset.view = ViewSpec{};
    preset.view->camera = ViewCamera{};
    preset.view->camera->yaw = 2e6;
    const std::optional<PresetDiagnostic> error = validate(preset, "my.json");
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->toString(),
              "my.json: view.camera.yaw: expected a number from -1e+06 to 1e+06, found 2e+06");
}

TEST(ViewSpec, ScrewAxesNamesRoundTrip) {
    for (const ScrewAxesShown shown : kScrewAxesShown)
        EXPECT_EQ(screwAxesShownFromName(screwAxesShownName(shown)), shown);
    EXPECT_EQ(screwAxesShownName(ScrewAxesShown::None), "none");
    EXPECT_FALSE(screwAxesShownFromName("Selected").has_value());
}
