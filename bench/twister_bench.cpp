// The Twister warp (issue 13): 100,000 vertices of a unit sphere warped by two handles, one
// update (TwisterWarp::apply over the vertices) per iteration, on 1 and 2 threads. Goal: under
// 10 ms an update on 2 cores. Two setups: the shipped spork's (radius 1.4 at each pole: about
// 70 % of the vertices within a radius) and one where every vertex is within both radii (the
// most work per vertex). Results in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "geometry/twister.h"

using namespace motionlab;

namespace {

constexpr int kVertices = 100000;

// kVertices points spread evenly over the unit sphere (the Fibonacci lattice).
std::vector<Vec3> spherePoints() {
    std::vector<Vec3> points(kVertices);
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kVertices; ++i) {
        const double y = 1.0 - 2.0 * (i + 0.5) / kVertices;
        const double r = std::sqrt(1.0 - y * y);
        points[i] = Vec3(r * std::cos(golden * i), y, r * std::sin(golden * i));
    }
    return points;
}

// The spork's handles: the top pulled up 1.5 and turned a quarter turn, the bottom held.
std::vector<TwisterHandle> sporkHandles(double radius) {
    const Quat quarter(std::cos(kPi / 4.0), 0.0, std::sin(kPi / 4.0), 0.0);
    const Pose top = Pose::fromPositionRotation(Vec3(0.0, 1.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0));
    const Pose bottom = Pose::fromPositionRotation(Vec3(0.0, -1.0, 0.0), Quat(1.0, 0.0, 0.0, 0.0));
    return {{top, Pose::fromPositionRotation(Vec3(0.0, 2.5, 0.0), quarter), radius},
            {bottom, bottom, radius}};
}

void BM_TwisterWarp(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    const double radius = state.range(1) == 0 ? 1.4 : 3.0;
    const std::vector<Vec3> rest = spherePoints();
    std::vector<Vec3> warped(rest.size());
    TwisterWarp warp;
    if (warp.assign(sporkHandles(radius))) state.SkipWithError("bad handles");
    warp.setThreadCount(threads);
    for (auto _ : state) {
        warp.apply(rest, warped);
        benchmark::DoNotOptimize(warped.data());
        benchmark::ClobberMemory();
    }
    state.counters["vertices"] = kVertices;
    state.counters["vertices/s"] = benchmark::Counter(
        static_cast<double>(kVertices), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TwisterWarp)
    ->ArgNames({"threads", "all_within"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Moving a handle and warping again, as the editor does while the user drags: assign() then
// apply(), two threads.
void BM_TwisterDragUpdate(benchmark::State& state) {
    const std::vector<Vec3> rest = spherePoints();
    std::vector<Vec3> warped(rest.size());
    std::vector<TwisterHandle> handles = sporkHandles(1.4);
    TwisterWarp warp;
    warp.setThreadCount(2);
    int frame = 0;
    for (auto _ : state) {
        handles[0].current.O.y = 2.0 + 0.001 * (frame++ % 500);
        if (warp.assign(handles)) state.SkipWithError("bad handles");
        warp.apply(rest, warped);
        benchmark::DoNotOptimize(warped.data());
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_TwisterDragUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
