// Subdivision benchmarks: 100 key poses refined to 6 levels (6,400 poses), per scheme, and
// sampling the refined motion. The goal is a re-subdivision on every frame of a drag.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "motion/motion.h"
#include "motion/subdivision.h"

using namespace motionlab;

namespace {

// A closed flight of n key poses, each turning by up to a radian from the last.
std::vector<Pose> flight(std::size_t n) {
    std::mt19937_64 engine(7);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
    };
    std::vector<Pose> poses;
    Pose p;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 2.0 * 3.14159265358979 * static_cast<double>(i) / static_cast<double>(n);
        p.Rx(uniform(-0.5, 0.5));
        p.Ry(uniform(-0.5, 0.5));
        p.Rz(uniform(-0.5, 0.5));
        p.O = Vec3(20.0 * std::cos(a), 20.0 * std::sin(a), uniform(-2, 2));
        poses.push_back(p);
    }
    return poses;
}

const Scheme kSchemes[] = {Scheme::FourPoint, Scheme::Jarek, Scheme::BSpline, Scheme::JSpline};

void BM_Subdivide100x6(benchmark::State& state) {
    const std::vector<Pose> keys = flight(100);
    const SubdivisionSettings settings{kSchemes[state.range(0)], 6, 1.5};
    const Interpolation mode =
        state.range(1) == 0 ? Interpolation::Screw : Interpolation::Decoupled;
    std::vector<Pose> out;
    SubdivisionWorkspace workspace;
    for (auto _ : state) {
        subdivide(keys, true, settings, mode, out, workspace);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
    state.SetLabel(std::string(schemeName(settings.scheme)) +
                   (state.range(1) == 0 ? " screw" : " decoupled"));
}
BENCHMARK(BM_Subdivide100x6)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

// What a drag costs per frame: re-subdivide and rebuild the polyscrew through 6,400 poses.
void BM_MotionUpdate100x6(benchmark::State& state) {
    std::vector<Pose> keys = flight(100);
    const SubdivisionSettings settings{kSchemes[state.range(0)], 6, 1.5};
    Motion motion;
    double step = 1e-3;
    for (auto _ : state) {
        keys[50].O.x += step;  // a changed key pose forces the rebuild, as a drag does
        step = -step;
        motion.update(keys, true, Interpolation::Screw, settings);
        benchmark::DoNotOptimize(motion.refinedPoses().data());
    }
    state.SetLabel(std::string(schemeName(settings.scheme)));
}
BENCHMARK(BM_MotionUpdate100x6)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_SampleRefined100k(benchmark::State& state) {
    const std::vector<Pose> keys = flight(100);
    Motion motion;
    motion.update(keys, true, Interpolation::Screw, {Scheme::Jarek, 6, 0.5});
    constexpr int kSamples = 100000;
    for (auto _ : state) {
        for (int i = 0; i < kSamples; ++i) {
            Pose p = motion.evaluate(i / static_cast<double>(kSamples - 1));
            benchmark::DoNotOptimize(p);
        }
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
}
BENCHMARK(BM_SampleRefined100k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
