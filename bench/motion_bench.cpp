// Core motion benchmarks: screw construction and evaluation against lerp + slerp, and polyscrew
// sampling. Inputs are generated once, outside the timed loops; results feed DoNotOptimize.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "math/quaternion.h"
#include "motion/decoupled.h"
#include "motion/polyscrew.h"
#include "motion/screw.h"

using namespace motionlab;

namespace {

std::vector<Pose> randomPoses(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 engine(seed);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
    };
    std::vector<Pose> poses;
    for (std::size_t i = 0; i < n; ++i) {
        const Quat q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        poses.push_back(
            Pose::fromPositionRotation(Vec3(uniform(-5, 5), uniform(-5, 5), uniform(-5, 5)), q));
    }
    return poses;
}

constexpr std::size_t kPairs = 1024;  // a working set that stays in cache

void BM_ScrewConstruct(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(kPairs + 1, 1);
    std::size_t i = 0;
    for (auto _ : state) {
        Screw s = makeScrew(poses[i], poses[i + 1]);
        benchmark::DoNotOptimize(s);
        i = (i + 1) % kPairs;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScrewConstruct);

void BM_ScrewEvaluate(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(kPairs + 1, 2);
    std::vector<Screw> screws;
    for (std::size_t i = 0; i < kPairs; ++i)
        screws.push_back(makeScrew(poses[i], poses[i + 1]));
    std::size_t i = 0;
    double t = 0.0;
    for (auto _ : state) {
        Pose p = screws[i].evaluate(t);
        benchmark::DoNotOptimize(p);
        i = (i + 1) % kPairs;
        t = t < 1.0 ? t + 0.001 : 0.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScrewEvaluate);

// The comparison the goal names: lerp of the origin plus slerp of the two rotations, computed
// from the two quaternions at each call (angle included), then turned into a frame.
void BM_LerpSlerpEvaluate(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(kPairs + 1, 2);
    std::vector<Quat> quats;
    for (const Pose& p : poses)
        quats.push_back(p.rotation());
    std::size_t i = 0;
    double t = 0.0;
    for (auto _ : state) {
        Pose p;
        frameFromQuat(slerp(quats[i], quats[i + 1], t), p.I, p.J, p.K);
        p.O = poses[i].O + t * (poses[i + 1].O - poses[i].O);
        benchmark::DoNotOptimize(p);
        i = (i + 1) % kPairs;
        t = t < 1.0 ? t + 0.001 : 0.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LerpSlerpEvaluate);

// Lerp + slerp with the arc angle precomputed too (DecoupledSegment): the cheapest decoupled form.
void BM_DecoupledSegmentEvaluate(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(kPairs + 1, 2);
    std::vector<DecoupledSegment> segments;
    for (std::size_t i = 0; i < kPairs; ++i)
        segments.push_back(makeDecoupledSegment(poses[i], poses[i + 1]));
    std::size_t i = 0;
    double t = 0.0;
    for (auto _ : state) {
        Pose p = segments[i].evaluate(t);
        benchmark::DoNotOptimize(p);
        i = (i + 1) % kPairs;
        t = t < 1.0 ? t + 0.001 : 0.0;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecoupledSegmentEvaluate);

// 10,000 samples of a 64-key-pose closed polyscrew (one iteration = the whole sweep).
void BM_PolyscrewSample10k(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(64, 3);
    const Polyscrew motion(poses, true, static_cast<Interpolation>(state.range(0)));
    constexpr int kSamples = 10000;
    for (auto _ : state) {
        for (int i = 0; i < kSamples; ++i) {
            Pose p = motion.evaluate(i / static_cast<double>(kSamples - 1));
            benchmark::DoNotOptimize(p);
        }
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
    state.SetLabel(state.range(0) == 0 ? "screw" : "decoupled");
}
BENCHMARK(BM_PolyscrewSample10k)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PolyscrewBuild(benchmark::State& state) {
    const std::vector<Pose> poses = randomPoses(static_cast<std::size_t>(state.range(0)), 4);
    Polyscrew motion;
    for (auto _ : state) {
        motion.assign(poses, true);
        benchmark::DoNotOptimize(motion);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_PolyscrewBuild)->Arg(100)->Arg(6400)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
