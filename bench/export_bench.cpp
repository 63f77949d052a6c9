// Export benchmarks (docs/benchmarks.md, "Export"): a motion baked to 10,000 frames and more
// (the shipped default preset, 1,000 samples a second) as GLB, glTF and CSV in memory; and a
// random world of 1,000 bugs (randomWorldSpec, as motionlab-cli simulate --bugs) over 600 steps,
// simulated and built, as GLB and CSV. Each reports the bytes it built.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "bugs/random_world.h"
#include "export/export.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"

using namespace motionlab;

namespace {

const std::filesystem::path kPresets = std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets";

Preset load(const char* name) {
    PresetLoadResult loaded = loadPreset(kPresets / name);
    if (!loaded.ok()) throw std::runtime_error(std::string("cannot load ") + name);
    return *loaded.preset;
}

void run(benchmark::State& state, const Preset& preset, const SceneMeshes* meshes,
         ExportFormat format, const ExportSettings& settings) {
    ExportResult result;
    for (auto _ : state) {
        result = buildExport(preset, meshes, format, settings, "bench");
        benchmark::DoNotOptimize(result.bytes.data());
    }
    if (!result.ok()) state.SkipWithError(result.error.c_str());
    state.counters["frames"] = static_cast<double>(result.frames);
    state.counters["bytes"] = static_cast<double>(result.bytes.size());
    state.SetItemsProcessed(state.iterations() * result.frames);
}

// range(0) frames of the default preset's motion (1,000 a second; frames - 1 thousandths of a
// second), in format range(1): 0 GLB, 1 glTF, 2 CSV.
void BM_ExportMotion(benchmark::State& state) {
    const Preset preset = load("default.json");
    const SceneMeshes meshes = *buildSceneMeshes(preset, kPresets, "bench").meshes;
    ExportSettings settings;
    settings.fps = 1000.0;
    settings.duration = static_cast<double>(state.range(0) - 1) / 1000.0;
    const ExportFormat formats[] = {ExportFormat::Glb, ExportFormat::Gltf, ExportFormat::Csv};
    run(state, preset, &meshes, formats[state.range(1)], settings);
}
BENCHMARK(BM_ExportMotion)
    ->ArgsProduct({{10001, 100001}, {0, 1, 2}})
    ->ArgNames({"frames", "format"})
    ->Unit(benchmark::kMillisecond);

// A random world of range(0) bugs (six legs each) over range(1) steps at 60 keys a second,
// simulated and built, in format range(2): 0 GLB, 2 CSV.
void BM_ExportBugs(benchmark::State& state) {
    Preset preset = load("forest.json");
    preset.bugs =
        randomWorldSpec(*preset.bugs, static_cast<std::size_t>(state.range(0)), preset.bugs->seed);
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.steps = state.range(1);
    const ExportFormat format = state.range(2) == 2 ? ExportFormat::Csv : ExportFormat::Glb;
    run(state, preset, nullptr, format, settings);
}
BENCHMARK(BM_ExportBugs)
    ->Args({1000, 600, 0})
    ->Args({1000, 600, 2})
    ->ArgNames({"bugs", "steps", "format"})
    ->Unit(benchmark::kMillisecond);

// The same world simulated alone (no keys kept): what the export adds to the simulation.
void BM_ExportBugsSimulationOnly(benchmark::State& state) {
    Preset preset = load("forest.json");
    preset.bugs = randomWorldSpec(*preset.bugs, 1000, preset.bugs->seed);
    ExportSettings settings;
    settings.content = ExportContent::Bugs;
    settings.steps = 600;
    settings.fps = 1.0;  // a key a minute: the first and the last state only
    run(state, preset, nullptr, ExportFormat::Glb, settings);
}
BENCHMARK(BM_ExportBugsSimulationOnly)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
