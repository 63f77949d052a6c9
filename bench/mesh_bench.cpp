// Building meshes (issue 12): the built-in icosphere at three levels, the shipped bunny read from
// its OBJ file, a large generated OBJ text parsed (the check and tinyobjloader together), and
// every mesh of the flying-bunny preset.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "geometry/obj_file.h"
#include "geometry/shape.h"
#include "preset/preset.h"
#include "preset/scene_meshes.h"

using namespace motionlab;

namespace {

const std::filesystem::path kPresets = std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets";

void BM_MakeIcosphere(benchmark::State& state) {
    const int level = static_cast<int>(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(makeIcosphere(1.0, level));
    state.counters["triangles"] = static_cast<double>(20 << (2 * level));
}
BENCHMARK(BM_MakeIcosphere)->Arg(3)->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond);

void BM_ReadBunnyObj(benchmark::State& state) {
    const std::filesystem::path file = kPresets / "meshes" / "bunny.obj";
    for (auto _ : state) {
        const ObjReadResult r = readObjMesh(file);
        if (!r.ok()) state.SkipWithError(r.error.c_str());
        benchmark::DoNotOptimize(r.mesh);
    }
}
BENCHMARK(BM_ReadBunnyObj)->Unit(benchmark::kMillisecond);

// An icosphere of the level as OBJ text ("v x y z" with 17 digits, "f a b c").
std::string icosphereObj(int level) {
    const TriMesh sphere = makeIcosphere(1.0, level);
    std::string text;
    char line[128];
    for (const Vec3& p : sphere.positions) {
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
        text += line;
    }
    for (const auto& t : sphere.triangles) {
        std::snprintf(line, sizeof line, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
        text += line;
    }
    return text;
}

void BM_ParseObjText(benchmark::State& state) {
    const std::string text = icosphereObj(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        const ObjReadResult r = parseObjMesh(text, "sphere.obj");
        if (!r.ok()) state.SkipWithError(r.error.c_str());
        benchmark::DoNotOptimize(r.mesh);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_ParseObjText)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_BuildSceneMeshesFlyingBunny(benchmark::State& state) {
    const PresetLoadResult loaded = loadPreset(kPresets / "flying-bunny.json");
    if (!loaded.ok()) {
        state.SkipWithError(loaded.error->toString().c_str());
        return;
    }
    for (auto _ : state) {
        const SceneMeshesResult r = buildSceneMeshes(*loaded.preset, kPresets, "flying-bunny.json");
        if (!r.ok()) state.SkipWithError(r.error->toString().c_str());
        benchmark::DoNotOptimize(r.meshes);
    }
}
BENCHMARK(BM_BuildSceneMeshesFlyingBunny)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
