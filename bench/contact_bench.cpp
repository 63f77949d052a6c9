// First contact along an 8-segment polyscrew (docs/contact.md, docs/benchmarks.md): a sphere of
// about 1,000 or 10,000 vertices flying down a corridor of 84 small boxes (1,008 triangles).
// In the miss case every box is beside the path, close enough for the broad phase to propose
// pairs on every segment, and every segment is searched; in the hit case one box stands in the
// last segment. Meshes, obstacles and the path are built once, outside the timed loop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "geometry/contact.h"
#include "motion/polyscrew.h"

using namespace motionlab;

namespace {

// A UV sphere of radius 1: rings x segments vertices plus the two poles.
TriMesh uvSphere(int rings, int segments) {
    TriMesh m;
    m.positions.push_back(Vec3(0, 0, 1));
    for (int r = 1; r <= rings; ++r) {
        const double theta = 3.141592653589793 * r / (rings + 1);
        for (int s = 0; s < segments; ++s) {
            const double phi = 2 * 3.141592653589793 * s / segments;
            m.positions.push_back(Vec3(std::sin(theta) * std::cos(phi),
                                       std::sin(theta) * std::sin(phi), std::cos(theta)));
        }
    }
    m.positions.push_back(Vec3(0, 0, -1));
    const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
    const int south = static_cast<int>(m.positions.size()) - 1;
    for (int s = 0; s < segments; ++s) {
        m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
        m.triangles.push_back({south, ring(rings, s + 1), ring(rings, s)});
        for (int r = 1; r < rings; ++r) {
            m.triangles.push_back({ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
            m.triangles.push_back({ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
        }
    }
    m.deriveEdges();
    return m;
}

TriMesh box(double side) {
    TriMesh m;
    const double h = side / 2;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back(Vec3((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h));
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    m.deriveEdges();
    return m;
}

Quat axisAngle(const Vec3& axis, double angle) {
    const Vec3 k = glm::normalize(axis);
    return Quat(std::cos(angle / 2), std::sin(angle / 2) * k.x, std::sin(angle / 2) * k.y,
                std::sin(angle / 2) * k.z);
}

struct Case {
    TriMesh object;
    ObstacleSet obstacles;
    Polyscrew path;
};

// 9 key poses 2 apart along x, spinning 0.5 rad a segment about x and tilting by up to 0.15
// rad; 83 boxes of side 0.5 at 1.9 to 3 from the x axis, and in the hit case one more at
// (15, 0, 0).
Case makeCase(int rings, int segments, bool hit, int pathSegments = 8) {
    Case c;
    c.object = uvSphere(rings, segments);
    std::mt19937_64 engine(12);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
    };
    std::vector<Pose> keys;
    const double step = 8.0 / pathSegments;
    for (int k = 0; k <= pathSegments; ++k) {
        const Quat spin = axisAngle(Vec3(1, 0, 0), 0.5 * k * step);
        const Quat tilt = axisAngle(Vec3(0, uniform(-1, 1), uniform(-1, 1)), uniform(0, 0.15));
        keys.push_back(Pose::fromPositionRotation(Vec3(2.0 * k * step, 0, 0), tilt * spin));
    }
    c.path.assign(keys, false);
    std::vector<TriMesh> meshes;
    std::vector<Pose> poses;
    for (int i = 0; i < 83; ++i) {
        const double angle = uniform(0, 2 * 3.141592653589793), radius = uniform(1.9, 3.0);
        meshes.push_back(box(0.5));
        poses.push_back(Pose::fromPositionRotation(
            Vec3(uniform(0, 16), radius * std::cos(angle), radius * std::sin(angle)),
            axisAngle(Vec3(uniform(-1, 1), uniform(-1, 1), 1), uniform(0, 3))));
    }
    if (hit) {
        meshes.push_back(box(0.5));
        poses.push_back(Pose::fromPositionRotation(Vec3(15, 0, 0), Quat(1, 0, 0, 0)));
    }
    c.obstacles.assign(meshes, poses);
    return c;
}

// range(0): 1,000 or 10,000 vertices; range(1): 1 for the hit case; range(2): threads.
void BM_FirstContact(benchmark::State& state) {
    const bool large = state.range(0) >= 10000;
    const Case c =
        large ? makeCase(99, 101, state.range(1) != 0) : makeCase(31, 32, state.range(1) != 0);
    ContactSolver solver;
    solver.setThreadCount(static_cast<int>(state.range(2)));
    std::optional<Contact> contact = solver.firstContact(c.path, c.object, c.obstacles);
    if (contact.has_value() != (state.range(1) != 0)) {
        state.SkipWithError("the case does not hit (or miss) as designed");
        return;
    }
    for (auto _ : state) {
        contact = solver.firstContact(c.path, c.object, c.obstacles);
        benchmark::DoNotOptimize(contact);
    }
    state.counters["vertices"] = static_cast<double>(c.object.positions.size());
    state.counters["u"] = contact ? contact->u : -1.0;
}
BENCHMARK(BM_FirstContact)
    ->ArgsProduct({{1000, 10000}, {0, 1}, {1, 2}})
    ->ArgNames({"vertices", "hit", "threads"})
    ->Unit(benchmark::kMillisecond);

// The same corridor through 128 key poses (what a refined motion gives the editor while a key
// pose is dragged), 1,000 vertices, miss.
void BM_FirstContactRefined(benchmark::State& state) {
    const Case c = makeCase(31, 32, false, 128);
    ContactSolver solver;
    std::optional<Contact> contact = solver.firstContact(c.path, c.object, c.obstacles);
    for (auto _ : state) {
        contact = solver.firstContact(c.path, c.object, c.obstacles);
        benchmark::DoNotOptimize(contact);
    }
    state.counters["segments"] = c.path.segmentCount();
    state.counters["u"] = contact ? contact->u : -1.0;
}
BENCHMARK(BM_FirstContactRefined)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
