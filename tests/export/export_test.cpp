// The export's entry points: formats, the settings' rules, errors that name the file and the
// field and write nothing, progress, cancel, limits.
#include <gtest/gtest.h>

#include <unistd.h>
#include <fstream>
#include <sstream>

#include "bugs/random_world.h"
#include "export/export.h"
#include "export_support.h"
#include "support/alloc_counter.h"

namespace motionlab::test {
namespace {

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A fresh folder under the system's temporary folder, removed at the end of the test.
class TempFolder {
  public:
    TempFolder() {
        path_ = std::filesystem::temp_directory_path() /
                ("motionlab-export-test-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempFolder() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(path_),
                                                      std::filesystem::directory_iterator()));
    }

  private:
    std::filesystem::path path_;
};

TEST(ExportFormat, ComesFromTheExtensionWhateverItsCase) {
    EXPECT_EQ(exportFormatFromPath("a/b.gltf"), ExportFormat::Gltf);
    EXPECT_EQ(exportFormatFromPath("B.GLTF"), ExportFormat::Gltf);
    EXPECT_EQ(exportFormatFromPath("c.Glb"), ExportFormat::Glb);
    EXPECT_EQ(exportFormatFromPath("trace.CSV"), ExportFormat::Csv);
    EXPECT_EQ(exportFormatFromPath("x.obj"), std::nullopt);
    EXPECT_EQ(exportFormatFromPath("gltf"), std::nullopt);
    EXPECT_EQ(exportFormatFromPath("x.gltf.bak"), std::nullopt);
}

TEST(ExportContentDefault, IsTheMotionWhenThereIsOneElseTheBugs) {
    EXPECT_EQ(defaultExportContent(loadShipped("default.json")), ExportContent::Motion);
    EXPECT_EQ(defaultExportContent(loadShipped("forest.json")), ExportContent::Bugs);
    Preset both = loadShipped("default.json");
    both.bugs = loadShipped("forest.json").bugs;
    EXPECT_EQ(defaultExportContent(both), ExportContent::Motion);
}

TEST(ExportSettingsRules, NameTheFieldOfTheFirstProblem) {
    EXPECT_EQ(validate(ExportSettings{}), std::nullopt);
    const auto fieldOf = [](const ExportSettings& settings) {
        const std::optional<FieldError> error = validate(settings);
        return error ? error->field : std::string("none");
    };
    ExportSettings s;
    for (double fps : {0.0, 0.5, 1000.5, std::nan(""), HUGE_VAL}) {
        s.fps = fps;
        EXPECT_EQ(fieldOf(s), "fps") << fps;
    }
    s.fps = kMaxExportFps;
    EXPECT_EQ(fieldOf(s), "none");
    for (double duration : {0.0, -1.0, 1e6 + 1, std::nan(""), HUGE_VAL, 1e-300}) {
        s.duration = duration;
        EXPECT_EQ(fieldOf(s), "duration") << duration;
    }
    s.duration = 1e6;
    EXPECT_EQ(fieldOf(s), "none");
    s.duration.reset();
    for (long long steps : {-1LL, 1'000'000'001LL}) {
        s.steps = steps;
        EXPECT_EQ(fieldOf(s), "steps") << steps;
    }
    s.steps = 1'000'000'000LL;
    EXPECT_EQ(fieldOf(s), "none");
    for (double sps : {0.0, 1000.5, std::nan("")}) {
        s.stepsPerSecond = sps;
        EXPECT_EQ(fieldOf(s), "steps_per_second") << sps;
    }
    s.stepsPerSecond = 60.0;
    s.duration = 2.0;
    EXPECT_EQ(fieldOf(s), "none");  // a motion export ignores the steps (with a warning)
    s.content = ExportContent::Bugs;
    EXPECT_EQ(fieldOf(s), "steps");
    const std::optional<FieldError> error = validate(s);
    ASSERT_TRUE(error.has_value());
    EXPECT_TRUE(has(error->message, "exclude")) << error->message;
}

TEST(ExportErrors, APresetWithoutTheContentSaysWhichFile) {
    const Preset bugs = loadShipped("forest.json");
    ExportResult result = buildExport(bugs, nullptr, ExportFormat::Csv, {}, "forest.json");
    EXPECT_EQ(result.error, "forest.json: has no motion section");
    EXPECT_TRUE(result.bytes.empty());
    EXPECT_FALSE(result.ok());

    const Preset motion = loadShipped("default.json");
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    result = buildExport(motion, nullptr, ExportFormat::Glb, settings, "default.json");
    EXPECT_EQ(result.error, "default.json: has no bugs section");
    EXPECT_TRUE(result.bytes.empty());

    // A motion's glTF needs the meshes; its CSV does not.
    result = buildExport(motion, nullptr, ExportFormat::Glb, {}, "default.json");
    EXPECT_TRUE(has(result.error, "default.json")) << result.error;
    EXPECT_TRUE(has(result.error, "meshes")) << result.error;
    EXPECT_TRUE(buildExport(motion, nullptr, ExportFormat::Csv, {}, "default.json").ok());
}

TEST(ExportErrors, BadSettingsNameTheFieldAndBuildNothing) {
    const Preset preset = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(preset);
    ExportSettings settings;
    settings.fps = std::nan("");
    ExportResult result = buildExport(preset, &meshes, ExportFormat::Gltf, settings, "p.json");
    EXPECT_EQ(result.error.rfind("fps: ", 0), 0u) << result.error;
    EXPECT_TRUE(has(result.error, "nan")) << result.error;
    EXPECT_TRUE(result.bytes.empty());
    settings.fps = 60.0;
    settings.duration = std::nan("");
    result = buildExport(preset, &meshes, ExportFormat::Gltf, settings, "p.json");
    EXPECT_EQ(result.error.rfind("duration: ", 0), 0u) << result.error;
    EXPECT_TRUE(result.bytes.empty());
}

TEST(ExportErrors, AFolderThatDoesNotExistNamesTheFileAndWritesNothing) {
    const Preset preset = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(preset);
    TempFolder folder;
    const std::filesystem::path file = folder.path() / "missing" / "out.glb";
    const ExportResult result = exportToFile(preset, &meshes, file, {}, "default.json");
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.error.rfind(file.string() + ": ", 0), 0u) << result.error;
    EXPECT_TRUE(has(result.error, "does not exist")) << result.error;
    EXPECT_TRUE(result.bytes.empty());
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "missing"));
    EXPECT_EQ(folder.entries(), 0u);

    const ExportResult unknown =
        exportToFile(preset, &meshes, folder.path() / "out.fbx", {}, "default.json");
    EXPECT_TRUE(has(unknown.error, "out.fbx")) << unknown.error;
    EXPECT_TRUE(has(unknown.error, ".gltf")) << unknown.error;
    EXPECT_EQ(folder.entries(), 0u);
}

TEST(ExportToFile, WritesWhatBuildExportBuilds) {
    const Preset preset = loadShipped("contact-box.json");
    const SceneMeshes meshes = meshesOf(preset);
    TempFolder folder;
    for (const char* name : {"out.gltf", "out.GLB", "out.csv"}) {
        const std::filesystem::path file = folder.path() / name;
        const ExportResult written = exportToFile(preset, &meshes, file, {}, "contact-box.json");
        ASSERT_TRUE(written.ok()) << written.error;
        const ExportResult built =
            buildExport(preset, &meshes, *exportFormatFromPath(file), {}, "contact-box.json");
        EXPECT_EQ(readFile(file), built.bytes) << name;
        EXPECT_FALSE(built.bytes.empty());
    }
    EXPECT_EQ(folder.entries(), 3u);  // no temporary file left behind
}

TEST(ExportProgress, RisesFromZeroToOne) {
    const Preset preset = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(preset);
    ExportSettings settings;
    settings.fps = 1000.0;
    settings.duration = 10.0;  // 10,001 samples
    for (ExportFormat format : {ExportFormat::Glb, ExportFormat::Csv}) {
        std::vector<double> fractions;
        const ExportResult result =
            buildExport(preset, &meshes, format, settings, "p.json", [&](double f) {
                fractions.push_back(f);
                return true;
            });
        ASSERT_TRUE(result.ok()) << result.error;
        ASSERT_GE(fractions.size(), 10u);
        EXPECT_EQ(fractions.front(), 0.0);
        EXPECT_EQ(fractions.back(), 1.0);
        EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    }
}

TEST(ExportCancel, ReturnsCancelledAndLeavesAPreviousFileAsItWas) {
    const Preset motion = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(motion);
    const Preset bugs = loadShipped("forest.json");
    TempFolder folder;
    for (const char* name : {"old.glb", "old.gltf", "old.csv"}) {
        const std::filesystem::path file = folder.path() / name;
        { std::ofstream(file) << "previous content"; }
        for (ExportContent content : {ExportContent::Motion, ExportContent::Bugs}) {
            ExportSettings settings;
            settings.content = content;
            settings.fps = 1000.0;
            if (content == ExportContent::Bugs)
                settings.steps = 3000;
            else
                settings.duration = 20.0;
            int calls = 0;
            const ExportResult result =
                exportToFile(content == ExportContent::Bugs ? bugs : motion, &meshes, file,
                             settings, "p.json", [&](double) { return ++calls < 3; });
            EXPECT_TRUE(result.cancelled) << name;
            EXPECT_FALSE(result.ok());
            EXPECT_TRUE(result.error.empty()) << result.error;
            EXPECT_TRUE(result.bytes.empty());
            EXPECT_EQ(calls, 3);
            EXPECT_EQ(readFile(file), "previous content");
        }
    }
    EXPECT_EQ(folder.entries(), 3u);
}

TEST(ExportLimits, AreRefusedBeforeAnythingIsBuilt) {
    const Preset motion = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(motion);
    ExportSettings settings;
    settings.fps = 1000.0;
    settings.duration = 1e6;  // a billion samples
    int calls = 0;
    const auto count = [&](double) {
        ++calls;
        return true;
    };
    ExportResult result =
        buildExport(motion, &meshes, ExportFormat::Glb, settings, "p.json", count);
    EXPECT_EQ(result.error.rfind("fps: ", 0), 0u) << result.error;
    EXPECT_TRUE(has(result.error, "5000000")) << result.error;

    Preset bugs = loadShipped("forest.json");
    bugs.bugs = randomWorldSpec(*bugs.bugs, 1000, 3);
    settings.content = ExportContent::Bugs;
    settings.duration.reset();
    settings.steps = 1'000'000'000;  // a billion keys of a thousand bugs
    result = buildExport(bugs, nullptr, ExportFormat::Csv, settings, "p.json", count);
    EXPECT_EQ(result.error.rfind("steps: ", 0), 0u) << result.error;
    EXPECT_TRUE(has(result.error, "50000000")) << result.error;
    EXPECT_EQ(calls, 0);
}

TEST(ExportWarnings, StepsOfAMotionAreIgnoredWithAWarning) {
    const Preset motion = loadShipped("default.json");
    ExportSettings settings;
    settings.steps = 10;
    const ExportResult result = buildExport(motion, nullptr, ExportFormat::Csv, settings, "p.json");
    ASSERT_TRUE(result.ok()) << result.error;
    ASSERT_EQ(result.warnings.size(), 1u);
    EXPECT_TRUE(has(result.warnings[0], "steps")) << result.warnings[0];
}

// Baking allocates nothing per sample or step: ten times the samples (or steps) cost at most a
// few more allocations (the output's growth, tinygltf's base64 text), not thousands.
TEST(ExportAllocations, DoNotGrowWithTheSamplesOrTheSteps) {
    const Preset motion = loadShipped("default.json");
    const SceneMeshes meshes = meshesOf(motion);
    const Preset bugs = loadShipped("sumo-ring.json");
    for (ExportFormat format : {ExportFormat::Gltf, ExportFormat::Glb, ExportFormat::Csv}) {
        std::size_t counts[2][2];
        for (int run = 0; run < 2; ++run) {
            ExportSettings settings;
            settings.fps = 1000.0;
            settings.duration = run == 0 ? 2.0 : 20.0;
            AllocationScope motionScope;
            EXPECT_TRUE(buildExport(motion, &meshes, format, settings, "p.json").ok());
            counts[0][run] = motionScope.count();
            settings.content = ExportContent::Bugs;
            settings.duration.reset();
            settings.steps = run == 0 ? 200 : 2000;
            AllocationScope bugsScope;
            EXPECT_TRUE(buildExport(bugs, nullptr, format, settings, "p.json").ok());
            counts[1][run] = bugsScope.count();
        }
        for (int content = 0; content < 2; ++content) {
            EXPECT_GT(counts[content][0], 0u);
            EXPECT_LE(counts[content][1], counts[content][0] + 40)
                << "format " << static_cast<int>(format) << " content " << content;
        }
    }
}

}  // namespace
}  // namespace motionlab::test
