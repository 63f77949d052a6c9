// The time of one first-contact query along a whole motion, this project's ContactSolver against
// FCL's continuous collision (contact_fcl.h: per segment, per obstacle), on the seeded cases of
// contact_fcl_compare (boxes and spheres against boxes; single screws, and polyscrews of 2 to 4
// key poses). Each iteration is one case, taken in turn from 64: the time is per query, on
// average over the cases. Geometry and BVHs are built before timing.
#include <benchmark/benchmark.h>

#include <optional>
#include <vector>

#include "contact_fcl.h"
#include "geometry/contact.h"
#include "motion/polyscrew.h"
#include "support/contact_reference.h"

using namespace motionlab;
using namespace motionlab::bench;

namespace {

constexpr int kCases = 64;

struct Prepared {
    std::vector<TriMesh> objects;
    std::vector<Polyscrew> paths;
    std::vector<ObstacleSet> obstacles;
    std::vector<FclCase> fcl;
};

// keyPoses: 2 for single screws, 0 for 2 to 4 key poses.
const Prepared& prepared(int keyPoses) {
    static Prepared single, poly;
    Prepared& p = keyPoses == 2 ? single : poly;
    if (!p.objects.empty()) return p;
    test::Random random(keyPoses == 2 ? 2026 : 2027);
    for (int n = 0; n < kCases; ++n) {
        const test::ContactCase c = test::randomContactCase(random, keyPoses, true);
        p.objects.push_back(c.object.mesh());
        p.paths.emplace_back(c.keyPoses, false);
        std::vector<TriMesh> meshes;
        for (const test::RefShape& s : c.obstacles)
            meshes.push_back(s.mesh());
        p.obstacles.emplace_back();
        p.obstacles.back().assign(meshes, c.obstaclePoses);
        p.fcl.push_back(fclCase(c));
    }
    return p;
}

void BM_Ours(benchmark::State& state) {
    const Prepared& p = prepared(static_cast<int>(state.range(0)));
    ContactSolver solver;
    int n = 0;
    for (auto _ : state) {
        const std::optional<Contact> c =
            solver.firstContact(p.paths[n], p.objects[n], p.obstacles[n]);
        benchmark::DoNotOptimize(c);
        n = (n + 1) % kCases;
    }
}

void BM_Fcl(benchmark::State& state) {
    const Prepared& p = prepared(static_cast<int>(state.range(0)));
    const FclMethod method = kFclMethods[static_cast<std::size_t>(state.range(1))];
    state.SetLabel(std::string(fclMethodName(method)));
    int n = 0;
    for (auto _ : state) {
        const std::optional<double> u = fclFirstContact(p.fcl[n], method);
        benchmark::DoNotOptimize(u);
        n = (n + 1) % kCases;
    }
}

}  // namespace

// range(0): 2 = single screws, 0 = polyscrews; range(1): the FCL method (kFclMethods).
BENCHMARK(BM_Ours)->Arg(2)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Fcl)->ArgsProduct({{2, 0}, {0, 1, 2, 3, 4, 5}})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
