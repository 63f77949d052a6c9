// Bug-world benchmarks: one step of a random world (randomWorldSpec: every behaviour, six legs
// a bug, about four neighbours within the repulsion radius) at 1,000, 10,000 and 100,000 bugs on
// one and two threads, and the same step with brute-force neighbours for comparison. The goal
// is 100,000 bugs at 60 steps a second on two cores: a step under 16.7 ms.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "bugs/grid.h"
#include "bugs/make_world.h"
#include "bugs/random_world.h"
#include "bugs/step.h"
#include "bugs/world.h"

using namespace motionlab;

namespace {

// A random world of n bugs, stepped until the first steps' transients (and buffer growth) are
// over.
BugWorld warmWorld(std::size_t n, const StepOptions& options, BugParams& params) {
    const BugWorldSpec spec = randomWorldSpec(BugWorldSpec{}, n, 7);
    params = spec.params();
    BugWorld world = makeWorld(spec);
    for (int i = 0; i < 5; ++i)
        stepWorld(world, params, options);
    return world;
}

// Bugs per second, and its inverse: the time per bug ("per_bug", printed as e.g. 150n for 150 ns).
void report(benchmark::State& state, std::size_t bugs) {
    const auto items = state.iterations() * static_cast<std::int64_t>(bugs);
    state.SetItemsProcessed(items);
    state.counters["per_bug"] = benchmark::Counter(
        static_cast<double>(items), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Steps a warm world of range(0) bugs on range(1) threads, finding neighbours by search.
void stepBenchmark(benchmark::State& state, NeighborSearch search) {
    const auto n = static_cast<std::size_t>(state.range(0));
    StepOptions options;
    options.threads = static_cast<int>(state.range(1));
    options.neighbors = search;
    BugParams params;
    BugWorld world = warmWorld(n, options, params);
    for (auto _ : state) {
        stepWorld(world, params, options);
        benchmark::DoNotOptimize(world.bodies.data());
    }
    report(state, n);
}

// One step with feet: range(0) bugs, range(1) threads.
void BM_StepWithFeet(benchmark::State& state) {
    stepBenchmark(state, NeighborSearch::Grid);
}
BENCHMARK(BM_StepWithFeet)
    ->ArgsProduct({{1000, 10000, 100000}, {1, 2}})
    ->ArgNames({"bugs", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same step with every pair tested: O(bugs^2).
void BM_StepBruteForce(benchmark::State& state) {
    stepBenchmark(state, NeighborSearch::BruteForce);
}
BENCHMARK(BM_StepBruteForce)
    ->ArgsProduct({{1000, 10000}, {1, 2}})
    ->ArgNames({"bugs", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Rebuilding the grid alone (counting sort of the centres), one thread.
void BM_BuildGrid(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const BugWorldSpec spec = randomWorldSpec(BugWorldSpec{}, n, 7);
    std::vector<Vec2> points;
    for (const BugSpec& b : spec.bugs)
        points.push_back(b.position);
    UniformGrid grid;
    for (auto _ : state) {
        buildGrid(grid, points, 10.0, 1);
        benchmark::DoNotOptimize(grid.items.data());
    }
    report(state, n);
}
BENCHMARK(BM_BuildGrid)->Arg(100000)->ArgName("bugs")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
