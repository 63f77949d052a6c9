// The uniform grid finds exactly the neighbours brute force finds, and a step through it gives
// bit-identical worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "bugs/behaviors.h"
#include "bugs/grid.h"
#include "bugs/random_world.h"
#include "support/bugs_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// Points in a few shapes: uniform, clustered, on a lattice (exactly on cell edges), repeated.
std::vector<Vec2> testPoints(Random& rng, int shape, std::size_t n) {
    std::vector<Vec2> points;
    for (std::size_t i = 0; i < n; ++i) {
        switch (shape) {
            case 0:
                points.emplace_back(rng.uniform(-50, 50), rng.uniform(-30, 30));
                break;
            case 1:
                points.emplace_back(rng.uniform(-2, 2) + 20 * (i % 3), rng.uniform(-2, 2));
                break;
            case 2:
                points.emplace_back(5.0 * static_cast<double>(i % 20),
                                    5.0 * static_cast<double>(i / 20));
                break;
            default:
                points.emplace_back(i % 2 ? 1.0 : -7.5, 3.25);
                break;
        }
    }
    return points;
}

}  // namespace

TEST(BugGrid, FindsTheSameNeighborsAsBruteForce) {
    Random rng(17);
    std::vector<std::uint32_t> fromGrid, fromAll;
    UniformGrid grid;  // reused: rebuilds must not keep stale cells
    for (int shape = 0; shape < 4; ++shape) {
        for (const std::size_t n : {1u, 7u, 400u, 5000u}) {
            const std::vector<Vec2> points = testPoints(rng, shape, n);
            for (const double cell : {5.0, 10.0}) {
                for (const int threads : {1, 2}) {
                    buildGrid(grid, points, cell, threads, false, 0);
                    for (int q = 0; q < 200; ++q) {
                        // Queries at points (on cell edges for the lattice) and anywhere.
                        const Vec2 p = q % 2 ? points[static_cast<std::size_t>(q) % n]
                                             : Vec2(rng.uniform(-60, 60), rng.uniform(-40, 40));
                        for (const double radius : {cell, cell / 2, 5.0 * (1 - 1e-16)}) {
                            if (radius > cell) continue;
                            gridNeighbors(grid, points, p, radius, fromGrid);
                            bruteForceNeighbors(points, p, radius, fromAll);
                            ASSERT_EQ(fromGrid, fromAll) << "shape " << shape << " n " << n;
                        }
                    }
                }
            }
        }
    }
}

TEST(BugGrid, FarAwayPointsLeaveTheCellsAtTheirSizeAndTheSearchExact) {
    Random rng(3);
    std::vector<Vec2> points = testPoints(rng, 0, 300);
    points.emplace_back(1e6, -1e6);   // a few far away: a grid over the bounding box would need
    points.emplace_back(-3e5, 2e5);   // 10^10 cells of 5, or cells 10^4 times larger
    points.emplace_back(1e13, 1e13);  // beyond the clamp of cell coordinates
    points.emplace_back(1e13 + 1, 1e13);
    UniformGrid grid;
    buildGrid(grid, points, 5.0, 1);
    EXPECT_EQ(grid.layout.cellSize, 5.0);
    EXPECT_EQ(grid.layout.bucketCount(), 1024u);  // whatever the extent
    std::vector<std::uint32_t> a, b;
    for (const Vec2& p : points) {
        gridNeighbors(grid, points, p, 5.0, a);
        bruteForceNeighbors(points, p, 5.0, b);
        ASSERT_EQ(a, b);
    }
    // And a query no point is near.
    gridNeighbors(grid, points, Vec2(-7e5, 7e5), 5.0, a);
    EXPECT_TRUE(a.empty());
}

TEST(BugGrid, KeepsThePointsOfABucketInIncreasingOrderAndTheInverseMapping) {
    Random rng(4);
    const std::vector<Vec2> points = testPoints(rng, 1, 5000);
    UniformGrid one, two;
    buildGrid(one, points, 5.0, 1);
    buildGrid(two, points, 5.0, 2, false, 0);  // shared between two threads whatever the size
    EXPECT_EQ(one.items, two.items);           // the stable order, whatever the threads
    EXPECT_EQ(one.bucketStart, two.bucketStart);
    for (std::size_t c = 0; c + 1 < one.bucketStart.size(); ++c)
        for (std::uint32_t s = one.bucketStart[c] + 1; s < one.bucketStart[c + 1]; ++s)
            ASSERT_LT(one.items[s - 1], one.items[s]);
    for (std::size_t i = 0; i < points.size(); ++i)
        ASSERT_EQ(one.items[one.slotOf[i]], i);
}

TEST(BugGrid, EachPointIsVisitedOnceEvenWhereCellsWrapOntoTheSameBuckets) {
    // 1000 points: a table of 32 x 32 buckets, so cells of 1 wrap every 32 units, and queries
    // near the table's edges wrap too.
    Random rng(5);
    std::vector<Vec2> points;
    for (int i = 0; i < 1000; ++i)
        points.emplace_back(rng.uniform(-100, 100), rng.uniform(-100, 100));
    UniformGrid grid;
    buildGrid(grid, points, 1.0, 1);
    ASSERT_EQ(grid.layout.columns(), 32u);
    ASSERT_EQ(grid.layout.rows(), 32u);
    std::vector<std::uint32_t> seen, a, b;
    for (int q = 0; q < 3000; ++q) {
        const Vec2 p(rng.uniform(-100, 100), rng.uniform(-100, 100));
        for (const double radius : {1.0, 0.5, 10.0, 40.0}) {
            seen.clear();
            forEachCandidate(grid, p.x, p.y, radius,
                             [&](std::uint32_t slot) { seen.push_back(slot); });
            std::sort(seen.begin(), seen.end());
            ASSERT_TRUE(std::adjacent_find(seen.begin(), seen.end()) == seen.end()) << radius;
            gridNeighbors(grid, points, p, radius, a);
            bruteForceNeighbors(points, p, radius, b);
            ASSERT_EQ(a, b);
        }
    }
}

TEST(BugGrid, SteppingThroughTheGridOrByBruteForceGivesBitIdenticalWorlds) {
    BugWorldSpec base;
    base.ring = Ring{Vec2(0, 0), 30};
    base.trees = {Tree{Vec2(5, 5), 2}, Tree{Vec2(-20, 10), 0.5}, Tree{Vec2(0, -25), 4}};
    const BugWorldSpec spec = randomWorldSpec(base, 300, 8);
    BugWorld grid = worldOf(spec), brute = worldOf(spec);
    StepOptions bruteForce;
    bruteForce.neighbors = NeighborSearch::BruteForce;
    for (int chunk = 0; chunk < 4; ++chunk) {
        run(grid, spec.params(), 50);
        run(brute, spec.params(), 50, bruteForce);
        ASSERT_EQ(stateHash(grid), stateHash(brute)) << "after step " << grid.step;
    }
}

// The box a submissive bug searches holds every bug it may choose (within the vicinity, in its
// 60-degree follow cone), checked by sampling the square densely at random headings, also at
// the headings where the cone's edge lies on an axis; and it is about half the square.
TEST(BugGrid, ASubmissiveSearchBoxHoldsItsWholeFollowConeInAboutHalfTheSquare) {
    Random rng(12);
    const double vicinity = 10.0;
    double areaRatio = 0.0;
    int headings = 0;
    for (int h = 0; h < 400; ++h) {
        // Random headings, and every multiple of 30 degrees (edges on the axes), a hair off too.
        double a = rng.uniform(-kPi, kPi);
        if (h % 4 == 0) a = (h / 4 % 12) * kPi / 6 + (h % 8 == 0 ? 0.0 : 1e-12);
        const double cosA = std::cos(a), sinA = std::sin(a);
        const double x = rng.uniform(-50, 50), y = rng.uniform(-50, 50);
        const SearchBox box = searchBox(Behavior::Submissive, x, y, cosA, sinA, vicinity);
        for (int k = 0; k < 4000; ++k) {
            // Points of the square, a quarter of them on the vicinity's circle.
            double ox = rng.uniform(-vicinity, vicinity), oy = rng.uniform(-vicinity, vicinity);
            if (k % 4 == 0) {
                const double t = rng.uniform(-kPi, kPi), r = vicinity * (1 - 1e-15);
                ox = r * std::cos(t);
                oy = r * std::sin(t);
            }
            if (!(ox * ox + oy * oy < vicinity * vicinity)) continue;
            if (!mayChoose(Behavior::Submissive, ox, oy, cosA, sinA, cosA, sinA, false)) continue;
            ASSERT_GE(x + ox, box.x0) << a;
            ASSERT_LE(x + ox, box.x1) << a;
            ASSERT_GE(y + oy, box.y0) << a;
            ASSERT_LE(y + oy, box.y1) << a;
        }
        areaRatio += (box.x1 - box.x0) * (box.y1 - box.y0) / (4 * vicinity * vicinity);
        ++headings;
    }
    EXPECT_LT(areaRatio / headings, 0.55);
    EXPECT_GT(areaRatio / headings, 0.35);
    // Other behaviours search the whole square.
    const SearchBox square = searchBox(Behavior::Aggressive, 1, 2, 1, 0, vicinity);
    EXPECT_LE(square.x0, 1 - vicinity);
    EXPECT_GE(square.x1, 1 + vicinity);
    EXPECT_LE(square.y0, 2 - vicinity);
    EXPECT_GE(square.y1, 2 + vicinity);
}
