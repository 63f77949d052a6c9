// Triangle meshes (geometry/mesh.h): edges derived once, bounding boxes, placement.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "support/mesh_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// Two triangles sharing the edge (1, 2), one with a repeated corner.
TriMesh quadAndSliver() {
    TriMesh mesh;
    mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
    mesh.triangles = {{0, 1, 2}, {2, 1, 3}, {3, 3, 0}};
    return mesh;
}

}  // namespace

TEST(TriMesh, DeriveEdgesListsEveryEdgeOnceOrderedAndSorted) {
    TriMesh mesh = quadAndSliver();
    mesh.deriveEdges();
    // (0,1) (0,2) (1,2) from the first, (1,3) (2,3) from the second, (0,3) from the sliver
    // (whose repeated corner gives no edge).
    const std::vector<std::array<std::int32_t, 2>> expected = {{0, 1}, {0, 2}, {0, 3},
                                                               {1, 2}, {1, 3}, {2, 3}};
    EXPECT_EQ(mesh.edges, expected);
}

TEST(TriMesh, DeriveEdgesReplacesEarlierEdges) {
    TriMesh mesh = quadAndSliver();
    mesh.edges = {{7, 9}};
    mesh.triangles = {{0, 1, 2}};
    mesh.deriveEdges();
    const std::vector<std::array<std::int32_t, 2>> expected = {{0, 1}, {0, 2}, {1, 2}};
    EXPECT_EQ(mesh.edges, expected);
    mesh.triangles.clear();
    mesh.deriveEdges();
    EXPECT_TRUE(mesh.edges.empty());
    EXPECT_TRUE(mesh.empty());
}

TEST(TriMesh, DeriveEdgesMatchesABruteForceSetOnRandomMeshes) {
    Random random(12);
    for (int trial = 0; trial < 50; ++trial) {
        TriMesh mesh;
        const int n = 3 + trial;
        mesh.positions.assign(n, Vec3(0.0));
        std::set<std::pair<int, int>> expected;
        for (int t = 0; t < 2 * n; ++t) {
            std::array<std::int32_t, 3> tri{};
            for (int& c : tri)
                c = static_cast<int>(random.uniform(0, n - 1e-9));
            mesh.triangles.push_back(tri);
            for (int k = 0; k < 3; ++k)
                if (tri[k] != tri[(k + 1) % 3])
                    expected.insert(
                        {std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3])});
        }
        mesh.deriveEdges();
        ASSERT_EQ(mesh.edges.size(), expected.size());
        std::size_t i = 0;
        for (const auto& [a, b] : expected) {
            EXPECT_EQ(mesh.edges[i][0], a);
            EXPECT_EQ(mesh.edges[i][1], b);
            ++i;
        }
    }
}

TEST(Box3, StartsEmptyAndGrowsToHoldEveryPoint) {
    Box3 box;
    EXPECT_TRUE(box.empty());
    box.add(Vec3(1, -2, 3));
    EXPECT_FALSE(box.empty());
    EXPECT_EQ(box.lo, Vec3(1, -2, 3));
    EXPECT_EQ(box.hi, Vec3(1, -2, 3));
    box.add(Vec3(-1, 5, 2));
    EXPECT_EQ(box.lo, Vec3(-1, -2, 2));
    EXPECT_EQ(box.hi, Vec3(1, 5, 3));
    Box3 other;
    box.add(other);  // an empty box changes nothing
    EXPECT_EQ(box.lo, Vec3(-1, -2, 2));
    EXPECT_EQ(box.hi, Vec3(1, 5, 3));
    other.add(Vec3(10, 10, 10));
    box.add(other);
    EXPECT_EQ(box.hi, Vec3(10, 10, 10));
    EXPECT_EQ(box.lo, Vec3(-1, -2, 2));
}

TEST(Box3, OverlapsWhenClosedBoxesShareAPoint) {
    Box3 a, b;
    a.add(Vec3(0, 0, 0));
    a.add(Vec3(1, 1, 1));
    b.add(Vec3(1, 1, 1));  // touches a at a corner
    b.add(Vec3(2, 2, 2));
    EXPECT_TRUE(a.overlaps(b));
    EXPECT_TRUE(b.overlaps(a));
    Box3 c;
    c.add(Vec3(1.0000001, 0, 0));
    c.add(Vec3(2, 1, 1));
    EXPECT_FALSE(a.overlaps(c));
    EXPECT_FALSE(c.overlaps(a));
    Box3 d;  // apart along z only
    d.add(Vec3(0, 0, 3));
    d.add(Vec3(1, 1, 4));
    EXPECT_FALSE(a.overlaps(d));
    EXPECT_FALSE(a.overlaps(Box3{}));
    EXPECT_FALSE(Box3{}.overlaps(a));
}

TEST(Bounds, IsTheBoxOfThePositions) {
    TriMesh mesh = quadAndSliver();
    mesh.positions.push_back(Vec3(-3, 0.5, 7));
    const Box3 box = bounds(mesh);
    EXPECT_EQ(box.lo, Vec3(-3, 0, 0));
    EXPECT_EQ(box.hi, Vec3(1, 1, 7));
    EXPECT_TRUE(bounds(TriMesh{}).empty());
}

TEST(Transformed, MapsEveryPositionByThePoseAndKeepsTopology) {
    Random random(3);
    TriMesh mesh = quadAndSliver();
    mesh.deriveEdges();
    const Pose pose = random.pose();
    const TriMesh world = transformed(mesh, pose);
    ASSERT_EQ(world.positions.size(), mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        // Independently: O + R p with R's columns I, J, K.
        const Vec3& p = mesh.positions[i];
        const Vec3 expected = pose.O + p.x * pose.I + p.y * pose.J + p.z * pose.K;
        EXPECT_NEAR(glm::length(world.positions[i] - expected), 0.0, 1e-12);
        // Distances are kept (rigid).
        EXPECT_NEAR(glm::length(world.positions[i] - world.positions[0]),
                    glm::length(p - mesh.positions[0]), 1e-12);
    }
    EXPECT_EQ(world.triangles, mesh.triangles);
    EXPECT_EQ(world.edges, mesh.edges);
}
