// The first contact along a whole motion (ContactSolver) against an independent reference
// (support/contact_reference.h): dense sampling of the pose with an exact discrete overlap test
// of triangles, then bisection. First the reference itself on cases with a closed form, then
// random boxes and spheres along random polyscrews among random obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "geometry/contact.h"
#include "geometry/mesh.h"
#include "motion/polyscrew.h"
#include "support/contact_reference.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

// [SECTION] The reference's own checks

TEST(TrianglesOverlap, DecidesTouchingSeparatedCrossingAndCoplanarTriangles) {
    const Vec3 a[3] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    // A vertex touching a's interior from above: touching counts.
    const Vec3 touching[3] = {Vec3(0.2, 0.2, 0), Vec3(0.2, 0.2, 1), Vec3(0.5, 0.7, 1)};
    EXPECT_TRUE(trianglesOverlap(a, touching));
    // The same lifted by 1e-9: apart.
    const Vec3 lifted[3] = {Vec3(0.2, 0.2, 1e-9), Vec3(0.2, 0.2, 1), Vec3(0.5, 0.7, 1)};
    EXPECT_FALSE(trianglesOverlap(a, lifted));
    // Piercing a's interior.
    const Vec3 piercing[3] = {Vec3(0.2, 0.2, -1), Vec3(0.3, 0.2, 1), Vec3(0.2, 0.3, 1)};
    EXPECT_TRUE(trianglesOverlap(a, piercing));
    // Two crossing edges, no vertex inside the other triangle (only the edge cross products
    // separate the near misses).
    const Vec3 edgeCross[3] = {Vec3(0.3, 0.3, 0), Vec3(0.3, 0.3, 2), Vec3(0.8, 0.8, 1)};
    const Vec3 edgeMiss[3] = {Vec3(0.51, 0.51, -1), Vec3(0.51, 0.51, 1), Vec3(2, 2, 0)};
    EXPECT_TRUE(trianglesOverlap(a, edgeCross));
    EXPECT_FALSE(trianglesOverlap(a, edgeMiss));
    // Coplanar: one inside the other, overlapping, and apart.
    const Vec3 inside[3] = {Vec3(0.1, 0.1, 0), Vec3(0.2, 0.1, 0), Vec3(0.1, 0.2, 0)};
    const Vec3 overlapping[3] = {Vec3(0.4, 0.4, 0), Vec3(1, 1, 0), Vec3(0.4, 1, 0)};
    const Vec3 apart[3] = {Vec3(0.6, 0.6, 0), Vec3(1, 1, 0), Vec3(0.6, 1, 0)};
    EXPECT_TRUE(trianglesOverlap(a, inside));
    EXPECT_TRUE(trianglesOverlap(inside, a));
    EXPECT_TRUE(trianglesOverlap(a, overlapping));
    EXPECT_FALSE(trianglesOverlap(a, apart));
}

TEST(ReferenceMeshes, AreClosedAndOutwardWithTheirSizes) {
    for (const TriMesh& mesh : {referenceBox(Vec3(1, 2, 3)), referenceIcosphere(0.7, 2)}) {
        // Closed: the divergence theorem gives the same volume from any origin, and every
        // triangle is counter-clockwise seen from outside (positive volume).
        double volume = 0.0;
        for (const auto& t : mesh.triangles)
            volume += glm::dot(mesh.positions[t[0]],
                               glm::cross(mesh.positions[t[1]], mesh.positions[t[2]])) /
                      6.0;
        EXPECT_GT(volume, 0.0);
        if (mesh.positions.size() == 8) {
            EXPECT_NEAR(volume, 6.0, 1e-12);
            EXPECT_EQ(mesh.triangles.size(), 12u);
        } else {
            EXPECT_EQ(mesh.triangles.size(), 320u);
            EXPECT_EQ(mesh.positions.size(), 162u);
            for (const Vec3& p : mesh.positions)
                EXPECT_NEAR(glm::length(p), 0.7, 1e-15);
            // Inscribed in the sphere, within the chord error of level 2.
            EXPECT_LT(volume, 4.0 / 3.0 * kPi * 0.343);
            EXPECT_GT(volume, 0.9 * 4.0 / 3.0 * kPi * 0.343);
        }
    }
}

TEST(ReferenceFirstContact, IsTheClosedFormForABoxTranslatingIntoAWall) {
    // A unit box from x = 0 to x = 2, then to x = 10; the wall's face at x = 4.5: the box's
    // front face (x + 0.5) reaches it at 2 + 8 t + 0.5 = 4.5, t = 1/4 of segment 1, u = 5/8.
    const TriMesh object = referenceBox(Vec3(1.0));
    const Pose start = Pose::identity();
    const std::vector<Pose> keys = {start,
                                    Pose::fromPositionRotation(Vec3(2, 0, 0), Quat(1, 0, 0, 0)),
                                    Pose::fromPositionRotation(Vec3(10, 0, 0), Quat(1, 0, 0, 0))};
    const Polyscrew path(keys, false);
    const std::vector<RefObstacle> wall = {referenceObstacle(
        referenceBox(Vec3(1, 4, 4)), Pose::fromPositionRotation(Vec3(5, 0, 0), Quat(1, 0, 0, 0)))};
    const std::optional<ReferenceContact> c = referenceFirstContact(path, object, wall, 100);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->segment, 1);
    EXPECT_NEAR(c->t, 0.25, 1e-12);
    EXPECT_NEAR(c->u, 0.625, 1e-12);
}

TEST(ReferenceFirstContact, IsTheClosedFormForABoxTurningIntoAWall) {
    // A unit box turning 1 radian about its own K axis; the wall's face at x = w: its corner
    // (0.5, -0.5) at angle theta is at x = r cos(theta - pi/4), r = sqrt(1/2), so it touches
    // at theta = pi/4 - acos(w / r).
    const TriMesh object = referenceBox(Vec3(1.0));
    const double w = 0.6;
    const double r = std::sqrt(0.5);
    const double theta = kPi / 4 - std::acos(w / r);
    const std::vector<Pose> keys = {
        Pose::identity(), Pose::fromPositionRotation(Vec3(0.0), axisAngle(Vec3(0, 0, 1), 1.0))};
    const Polyscrew path(keys, false);
    const std::vector<RefObstacle> wall = {
        referenceObstacle(referenceBox(Vec3(1, 4, 4)),
                          Pose::fromPositionRotation(Vec3(w + 0.5, 0, 0), Quat(1, 0, 0, 0)))};
    const std::optional<ReferenceContact> c = referenceFirstContact(path, object, wall, 100);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, theta, 1e-12);
}

TEST(ReferenceFirstContact, IsZeroForAStartTouchingAndNothingForAMiss) {
    const TriMesh object = referenceBox(Vec3(1.0));
    const std::vector<Pose> keys = {Pose::identity(),
                                    Pose::fromPositionRotation(Vec3(0, 5, 0), Quat(1, 0, 0, 0))};
    const Polyscrew path(keys, false);
    const std::vector<RefObstacle> touching = {referenceObstacle(
        referenceBox(Vec3(1.0)), Pose::fromPositionRotation(Vec3(1, 0, 0), Quat(1, 0, 0, 0)))};
    const std::optional<ReferenceContact> c = referenceFirstContact(path, object, touching, 100);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->u, 0.0);
    const std::vector<RefObstacle> beside = {referenceObstacle(
        referenceBox(Vec3(1.0)), Pose::fromPositionRotation(Vec3(1.001, 2, 0), Quat(1, 0, 0, 0)))};
    EXPECT_FALSE(referenceFirstContact(path, object, beside, 100));
}

// [SECTION] The solver against the reference

namespace {

// How far the reported contact is from being a touch of its two features at its own pose: the
// largest distance from the reported point to either feature (the moving one placed at the
// pose of the contact's segment and t), and how far u is from (segment + t) / m.
double touchError(const Contact& c, const Polyscrew& path, const TriMesh& object,
                  const std::vector<TriMesh>& obstacles, const std::vector<Pose>& poses) {
    const Pose pose = path.evaluateSegment(c.segment, c.t);
    const TriMesh& mesh = obstacles[c.obstacle];
    const Pose& place = poses[c.obstacle];
    auto moving = [&](int i) { return pose.transformPoint(object.positions[i]); };
    auto still = [&](int i) { return place.transformPoint(mesh.positions[i]); };
    double error = std::abs(c.u - (c.segment + c.t) / path.segmentCount());
    const Vec3& p = c.point;
    switch (c.kind) {
        case ContactKind::VertexFace: {
            const auto& f = mesh.triangles[c.feature[1]];
            error = std::max({error, glm::length(p - moving(c.feature[0])),
                              pointTriangleDistance(p, still(f[0]), still(f[1]), still(f[2]))});
            break;
        }
        case ContactKind::FaceVertex: {
            const auto& f = object.triangles[c.feature[0]];
            error = std::max({error, glm::length(p - still(c.feature[1])),
                              pointTriangleDistance(p, moving(f[0]), moving(f[1]), moving(f[2]))});
            break;
        }
        case ContactKind::EdgeEdge: {
            const auto& e = object.edges[c.feature[0]];
            const auto& g = mesh.edges[c.feature[1]];
            error =
                std::max({error, glm::length(p - closestOnSegment(p, moving(e[0]), moving(e[1]))),
                          glm::length(p - closestOnSegment(p, still(g[0]), still(g[1])))});
            break;
        }
    }
    return error;
}

struct Tally {
    int cases = 0, referenceHits = 0, agreed = 0, earlierTouches = 0, touchesOnlyExact = 0;
    double worstAgreement = 0.0;  // the largest |u - u_reference| among the agreeing cases
};

// Runs count seeded random cases (keyPoses as randomContactCase takes it) and checks each.
Tally compareWithReference(std::uint64_t seed, int count, int keyPoses,
                           CaseMotion motion = CaseMotion::Screw) {
    Random random(seed);
    ContactSolver solver;
    Tally tally;
    for (int n = 0; n < count; ++n) {
        const ContactCase c = randomContactCase(random, keyPoses, false, motion);
        const TriMesh object = c.object.mesh();
        std::vector<TriMesh> meshes;
        std::vector<RefObstacle> reference;
        for (std::size_t j = 0; j < c.obstacles.size(); ++j) {
            meshes.push_back(c.obstacles[j].mesh());
            reference.push_back(referenceObstacle(meshes.back(), c.obstaclePoses[j]));
        }
        ObstacleSet obstacles;
        obstacles.assign(meshes, c.obstaclePoses);
        const Polyscrew path(c.keyPoses, false);
        const std::optional<Contact> exact = solver.firstContact(path, object, obstacles);
        const std::optional<ReferenceContact> sampled =
            referenceFirstContact(path, object, reference, 1000);
        ++tally.cases;
        const std::string where = "seed " + std::to_string(seed) + ", case " + std::to_string(n);
        if (exact) {
            const double scale = std::max(1.0, glm::length(exact->point));
            EXPECT_LE(touchError(*exact, path, object, meshes, c.obstaclePoses), 1e-9 * scale)
                << where << ": the reported contact is not a touch of its features";
        }
        if (sampled) {
            ++tally.referenceHits;
            if (!exact) {
                ADD_FAILURE() << where << ": the reference touches at u = " << sampled->u;
                continue;
            }
            const double difference = std::abs(exact->u - sampled->u);
            if (difference <= 1e-9) {
                ++tally.agreed;
                tally.worstAgreement = std::max(tally.worstAgreement, difference);
            } else {
                EXPECT_LT(exact->u, sampled->u)
                    << where << ": the reference touches first, at u = " << sampled->u;
                ++tally.earlierTouches;  // a real touch, checked above
            }
        } else if (exact) {
            ++tally.touchesOnlyExact;  // a graze between samples, checked above
        }
    }
    return tally;
}

// The comparison is not vacuous (the cases are placed so that many touch) and nearly every
// touch agrees to 1e-9 (the others are earlier exact touches, checked as real in
// compareWithReference); prints the tally.
void expectMostlyAgreement(const char* what, const Tally& t) {
    EXPECT_GE(t.referenceHits, t.cases / 4) << what;
    EXPECT_GE(t.agreed, t.referenceHits * 9 / 10) << what;
    std::cout << what << ": " << t.cases << " cases, " << t.referenceHits
              << " touch in the reference, " << t.agreed << " agree (worst " << t.worstAgreement
              << "), " << t.earlierTouches << " exact earlier, " << t.touchesOnlyExact
              << " exact only\n";
}

}  // namespace

TEST(ContactReference, AgreesWithTheSolverOnRandomBoxesAndSpheresAlongSingleScrews) {
    expectMostlyAgreement("single screws", compareWithReference(12, 300, 2));
}

TEST(ContactReference, AgreesWithTheSolverOnRandomBoxesAndSpheresAlongPolyscrews) {
    expectMostlyAgreement("polyscrews", compareWithReference(1212, 300, 0));
}

TEST(ContactReference, AgreesWithTheSolverOnPureTranslationsAndPureRotations) {
    expectMostlyAgreement("translations", compareWithReference(7, 100, 0, CaseMotion::Translation));
    expectMostlyAgreement("rotations", compareWithReference(8, 100, 0, CaseMotion::Rotation));
}
