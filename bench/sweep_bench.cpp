// Swept volumes (docs/sweep.md, docs/benchmarks.md): the dart along presets/screwbender.json (its
// jarek scheme at 4 levels) at 256 voxels across the sweep's extent, the voxel being the largest
// side of the sweep's bounding box over 256. The preset, its motion and the sample poses' box are
// built once, outside the timed loop; each iteration is one whole sweepVolume (object level set,
// samples, union, boundary mesh, volume and area). Arg: the method (0 resample, 1 meshToLevelSet
// per sample) and the voxels across.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "geometry/shape.h"
#include "geometry/sweep.h"
#include "motion/motion.h"
#include "preset/preset.h"

using namespace motionlab;

namespace {

const std::filesystem::path kPresets = std::filesystem::path(MOTIONLAB_SOURCE_DIR) / "presets";

void BM_SweepDartAlongScrewbender(benchmark::State& state) {
    const PresetLoadResult loaded = loadPreset(kPresets / "screwbender.json");
    if (!loaded.ok()) {
        state.SkipWithError(loaded.error->toString().c_str());
        return;
    }
    Motion motion;
    motion.update(loaded.preset->motion);
    const TriMesh dart = makeDart(1.0);
    // The sweep's extent, from samples a hundredth of a unit apart.
    std::vector<Pose> poses;
    sweepPoses(motion.path(), dart, 0.01, poses);
    Box3 box;
    for (const Pose& pose : poses)
        for (const Vec3& p : dart.positions)
            box.add(pose.transformPoint(p));
    const Vec3 side = box.hi - box.lo;
    SweepSettings settings;
    settings.voxel = std::max({side.x, side.y, side.z}) / static_cast<double>(state.range(1));
    settings.method =
        state.range(0) == 0 ? SweepMethod::ResampleObject : SweepMethod::MeshPerSample;
    SweepResult result;
    for (auto _ : state) {
        result = sweepVolume(dart, motion.path(), settings);
        if (!result.ok()) {
            state.SkipWithError(result.error.c_str());
            return;
        }
        benchmark::DoNotOptimize(result.volume);
    }
    state.counters["voxel"] = settings.voxel;
    state.counters["samples"] = result.samples;
    state.counters["triangles"] = static_cast<double>(result.boundary->triangles.size());
}
BENCHMARK(BM_SweepDartAlongScrewbender)
    ->Args({0, 256})
    ->Args({1, 256})
    ->Args({0, 128})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
