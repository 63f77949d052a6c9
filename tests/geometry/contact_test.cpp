// Exact contact under screw motions: each kind against a closed form (translations and turns
// onto planes, edges and vertices), tangency, a motion that starts touching, the intervals of
// allContacts, bi-invariance, and no allocation on a repeated query.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "geometry/contact.h"
#include "geometry/contact_detail.h"
#include "geometry/contact_meshes.h"
#include "geometry/shape.h"
#include "motion/polyscrew.h"
#include "support/alloc_counter.h"
#include "support/test_support.h"

using namespace motionlab;
using motionlab::test::axisAngle;
using motionlab::test::Random;
using motionlab::test::testBox;
using motionlab::test::testIcosphere;

namespace {

const double kRoot2 = std::sqrt(2.0);

Pose at(const Vec3& position, const Quat& rotation = Quat(1, 0, 0, 0)) {
    return Pose::fromPositionRotation(position, rotation);
}

// The rigid motion "rotate by angle about the line (point, axis)".
Pose turnAbout(const Vec3& point, const Vec3& axis, double angle) {
    return test::screwDisplacement(point, axis, angle);
}

// The rotation that takes the cube's diagonal (1, 1, 1) to +z.
Quat diagonalUpward() {
    const Vec3 d = glm::normalize(Vec3(1, 1, 1)), z(0, 0, 1);
    return axisAngle(glm::cross(d, z), std::acos(glm::dot(d, z)));
}

struct Scene {
    std::vector<TriMesh> meshes;
    std::vector<Pose> poses;
    ObstacleSet set() const {
        ObstacleSet s;
        s.assign(meshes, poses);
        return s;
    }
    void add(TriMesh mesh, const Pose& pose) {
        meshes.push_back(std::move(mesh));
        poses.push_back(pose);
    }
};

// A 20 x 20 floor whose top is the plane z = 0.
Scene floorScene() {
    Scene scene;
    scene.add(testBox(Vec3(20, 20, 1)), at(Vec3(0, 0, -0.5)));
    return scene;
}

std::optional<Contact> first(std::span<const Pose> keys, const TriMesh& object,
                             const ObstacleSet& obstacles) {
    const Polyscrew path(keys, false);
    ContactSolver solver;
    return solver.firstContact(path, object, obstacles);
}

}  // namespace

TEST(ContactMeshes, TestBoxAndIcosphereAreOutwardAndClosed) {
    for (const TriMesh& m : {testBox(Vec3(1, 2, 3)), testIcosphere(1.0, 2)}) {
        for (const auto& t : m.triangles) {
            const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
            EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0);
        }
        // Closed: V - E + F = 2.
        EXPECT_EQ(static_cast<int>(m.positions.size() - m.edges.size() + m.triangles.size()), 2);
    }
}

TEST(Contact, BoxTranslatingOntoAFloorTouchesAtTheClosedFormTime) {
    // The unit box's bottom (centre - 0.5) reaches z = 0 when the centre, going from z = 3 to
    // z = -2, is at 0.5: t = 2.5 / 5.
    const ObstacleSet floor = floorScene().set();
    const Pose keys[] = {at(Vec3(0.3, -0.2, 3)), at(Vec3(0.3, -0.2, -2))};
    const std::optional<Contact> c = first(keys, testBox(Vec3(1)), floor);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, 0.5, 1e-12);
    EXPECT_EQ(c->segment, 0);
    EXPECT_NEAR(c->t, 0.5, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::VertexFace);
    EXPECT_EQ(c->obstacle, 0);
    EXPECT_NEAR(c->point.z, 0.0, 1e-12);
    EXPECT_NEAR(std::abs(c->point.x - 0.3), 0.5, 1e-12);
    EXPECT_NEAR(c->normal.z, 1.0, 1e-15);
}

TEST(Contact, URunsOverTheSegmentsInOrder) {
    // Three key poses, the floor reached on the second segment: z from 2 to -2 touches when the
    // centre is at 0.5, t = 1.5 / 4, u = (1 + t) / 2.
    const ObstacleSet floor = floorScene().set();
    const Pose keys[] = {at(Vec3(-3, 0, 2)), at(Vec3(0, 0, 2)), at(Vec3(0, 0, -2))};
    const std::optional<Contact> c = first(keys, testBox(Vec3(1)), floor);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->segment, 1);
    EXPECT_NEAR(c->t, 1.5 / 4, 1e-12);
    EXPECT_NEAR(c->u, (1 + 1.5 / 4) / 2, 1e-12);
}

TEST(Contact, ARodTurningOntoAFloorTouchesAtTheClosedFormAngle) {
    // A 4 x 0.2 x 0.2 rod hinged at its end (0, 0, 1), turning about +y by 0.6 rad: its lower
    // tip vertices (4, +-0.1, -0.1) from the hinge reach z = 0 where
    // 4 sin(phi) + 0.1 cos(phi) = 1.
    const ObstacleSet floor = floorScene().set();
    const Pose start = at(Vec3(2, 0, 1));
    const Pose end = turnAbout(Vec3(0, 0, 1), Vec3(0, 1, 0), 0.6) * start;
    const Pose keys[] = {start, end};
    const std::optional<Contact> c = first(keys, testBox(Vec3(4, 0.2, 0.2)), floor);
    ASSERT_TRUE(c);
    const double phi = std::asin(1.0 / std::sqrt(16.0 + 0.01)) - std::atan2(0.1, 4.0);
    EXPECT_NEAR(c->u, phi / 0.6, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::VertexFace);
    EXPECT_NEAR(c->point.z, 0.0, 1e-11);
    EXPECT_NEAR(c->point.x, 4 * std::cos(phi) - 0.1 * std::sin(phi), 1e-11);
    EXPECT_NEAR(c->normal.z, 1.0, 1e-15);
}

TEST(Contact, CrossedRidgesMeetEdgeToEdge) {
    // A unit cube turned 45 degrees about x has a ridge along x at its centre - 1/sqrt(2); one
    // turned about y has a ridge along y at its centre + 1/sqrt(2). Translating down from
    // z = 3 to z = -1, the ridges cross at z = 1/sqrt(2) when 3 - 4 t - 1/sqrt(2) = 1/sqrt(2).
    Scene scene;
    scene.add(testBox(Vec3(1)), at(Vec3(0), axisAngle(Vec3(0, 1, 0), kPi / 4)));
    const Quat q = axisAngle(Vec3(1, 0, 0), kPi / 4);
    const Pose keys[] = {at(Vec3(0, 0, 3), q), at(Vec3(0, 0, -1), q)};
    const std::optional<Contact> c = first(keys, testBox(Vec3(1)), scene.set());
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, (3 - kRoot2) / 4, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::EdgeEdge);
    EXPECT_NEAR(glm::length(c->point - Vec3(0, 0, 1 / kRoot2)), 0.0, 1e-11);
    EXPECT_NEAR(c->normal.z, 1.0, 1e-12);
}

TEST(Contact, ARidgeTurningOntoAStaticRidgeMeetsAtTheClosedFormAngle) {
    // The moving ridge lies on the x axis from x = 1.5 to 2.5 and turns about the y axis
    // through the origin by 0.6 rad; the static ridge runs along y through (2 cos 0.3, 0,
    // -2 sin 0.3). They cross at the turn 0.3, t = 0.5, at that point.
    const double s = 0.4, x0 = 2 * std::cos(0.3), z0 = 2 * std::sin(0.3);
    Scene scene;
    scene.add(testBox(Vec3(s, 1, s)),
              at(Vec3(x0, 0, -z0 - s / kRoot2), axisAngle(Vec3(0, 1, 0), kPi / 4)));
    const Pose start = at(Vec3(2, 0, s / kRoot2), axisAngle(Vec3(1, 0, 0), kPi / 4));
    const Pose end = turnAbout(Vec3(0), Vec3(0, 1, 0), 0.6) * start;
    const Pose keys[] = {start, end};
    const std::optional<Contact> c = first(keys, testBox(Vec3(1, s, s)), scene.set());
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, 0.5, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::EdgeEdge);
    EXPECT_NEAR(glm::length(c->point - Vec3(x0, 0, -z0)), 0.0, 1e-11);
    EXPECT_NEAR(glm::length(c->normal - Vec3(std::sin(0.3), 0, std::cos(0.3))), 0.0, 1e-12);
}

TEST(Contact, AFaceComingDownOnAnUpturnedCornerIsFaceVertex) {
    // A unit cube with a diagonal vertical has a corner at sqrt(3)/2 above its centre; a
    // 2 x 2 x 0.5 slab coming down from z = 3 to z = 0 meets it with the middle of its bottom
    // face when its centre is at 0.25 + sqrt(3)/2.
    const Quat diagonalUp = diagonalUpward();
    Scene scene;
    scene.add(testBox(Vec3(1)), at(Vec3(0), diagonalUp));
    const Pose keys[] = {at(Vec3(0, 0, 3)), at(Vec3(0, 0, 0))};
    const std::optional<Contact> c = first(keys, testBox(Vec3(2, 2, 0.5)), scene.set());
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, (3 - 0.25 - std::sqrt(3.0) / 2) / 3, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::FaceVertex);
    EXPECT_NEAR(glm::length(c->point - Vec3(0, 0, std::sqrt(3.0) / 2)), 0.0, 1e-12);
    EXPECT_NEAR(c->normal.z, 1.0, 1e-12);
}

TEST(Contact, AFaceTurningOntoACornerIsFaceVertex) {
    // A 4 x 1 x 0.1 plate lying along +x from its hinge line x = 0, z = 1 (along y) turns
    // down about +y by 1 rad onto the corner of a small cube standing on its diagonal at
    // (2, 0, 0), which the middle of its bottom face meets first.
    const Quat diagonalUp = diagonalUpward();
    Scene scene;
    const double apex = std::sqrt(3.0) / 2 * 0.2;  // a 0.2 cube's corner above its centre
    scene.add(testBox(Vec3(0.2)), at(Vec3(2, 0, -apex), diagonalUp));
    // The plate: 4 x 1 x 0.1, its hinge edge-line at (0, 0, 1), lying along +x.
    const Pose start = at(Vec3(2, 0, 1));
    const Pose end = turnAbout(Vec3(0, 0, 1), Vec3(0, 1, 0), 1.0) * start;
    const Pose keys[] = {start, end};
    const std::optional<Contact> c = first(keys, testBox(Vec3(4, 1, 0.1)), scene.set());
    ASSERT_TRUE(c);
    // The corner (2, 0, 0) relative to the hinge is (2, -1): at distance sqrt(5), at angle
    // atan(1/2) below the horizontal. The bottom face is the line at signed distance 0.05
    // below the plate's mid-line through the hinge; it reaches the corner where
    // sqrt(5) sin(atan(1/2) - phi) = 0.05.
    const double phi = std::atan(0.5) - std::asin(0.05 / std::sqrt(5.0));
    EXPECT_NEAR(c->u, phi, 1e-12);
    EXPECT_EQ(c->kind, ContactKind::FaceVertex);
    EXPECT_NEAR(glm::length(c->point - Vec3(2, 0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(c->normal - Vec3(std::sin(phi), 0, std::cos(phi))), 0.0, 1e-12);
}

TEST(Contact, AGrazeIsAContact) {
    // A cube of side 1 turning about z by -90 degrees: its corner (0.5, 0.5) passes through
    // angle 0 at t = 0.5, at radius sqrt(2)/2, tangent to the wall x = sqrt(2)/2.
    const Pose start = at(Vec3(0));
    const Pose end = at(Vec3(0), axisAngle(Vec3(0, 0, 1), -kPi / 2));
    const Pose keys[] = {start, end};
    for (const double gap : {0.0, 1e-6}) {
        Scene scene;
        scene.add(testBox(Vec3(1, 10, 10)), at(Vec3(kRoot2 / 2 + 0.5 + gap, 0, 0)));
        const std::optional<Contact> c = first(keys, testBox(Vec3(1)), scene.set());
        if (gap > 0.0) {
            EXPECT_FALSE(c) << "u = " << c->u;
            continue;
        }
        ASSERT_TRUE(c);
        EXPECT_NEAR(c->u, 0.5, 1e-7)
            << contactKindName(c->kind) << " " << c->feature[0] << " " << c->feature[1];
        EXPECT_NEAR(c->point.x, kRoot2 / 2, 1e-12);
        EXPECT_NEAR(c->normal.x, -1.0, 1e-9);
    }
}

TEST(Contact, AMotionThatStartsTouchingReportsZero) {
    const ObstacleSet floor = floorScene().set();
    const TriMesh box = testBox(Vec3(1));
    // Resting on the floor, lifting off.
    const Pose resting[] = {at(Vec3(0, 0, 0.5)), at(Vec3(0, 0, 3))};
    std::optional<Contact> c = first(resting, box, floor);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->u, 0.0);
    EXPECT_EQ(c->t, 0.0);
    // Sunk into the floor (its bottom 0.2 below), lifting off.
    const Pose sunk[] = {at(Vec3(0, 0, 0.3)), at(Vec3(0, 0, 3))};
    c = first(sunk, box, floor);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->u, 0.0);
    EXPECT_NEAR(c->point.z, 0.0, 1e-12);
    // Above it, lifting off: no contact.
    const Pose above[] = {at(Vec3(0, 0, 0.5 + 1e-6)), at(Vec3(0, 0, 3))};
    EXPECT_FALSE(first(above, box, floor));
}

TEST(Contact, AllContactsListsEachIntervalsStartInOrder) {
    // A unit cube sliding along x from 0 to 8 through two slabs x in [2, 2.5] and [5, 5.5]:
    // it enters them when its centre is at 1.5 and 4.5.
    Scene scene;
    scene.add(testBox(Vec3(0.5, 4, 4)), at(Vec3(2.25, 0, 0)));
    scene.add(testBox(Vec3(0.5, 4, 4)), at(Vec3(5.25, 0, 0)));
    const ObstacleSet slabs = scene.set();
    const Pose keys[] = {at(Vec3(0)), at(Vec3(8, 0, 0))};
    const Polyscrew path(keys, false);
    ContactSolver solver;
    const std::vector<Contact> all = solver.allContacts(path, testBox(Vec3(1)), slabs);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[0].u, 1.5 / 8, 1e-12);
    EXPECT_EQ(all[0].obstacle, 0);
    EXPECT_NEAR(all[1].u, 4.5 / 8, 1e-12);
    EXPECT_EQ(all[1].obstacle, 1);
    const std::optional<Contact> c = solver.firstContact(path, testBox(Vec3(1)), slabs);
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, all[0].u, 1e-15);

    // Starting inside the first slab: an interval at 0, then the second slab.
    const Pose inside[] = {at(Vec3(2.25, 0, 0)), at(Vec3(8, 0, 0))};
    const Polyscrew fromInside(inside, false);
    const std::vector<Contact> again = solver.allContacts(fromInside, testBox(Vec3(1)), slabs);
    ASSERT_EQ(again.size(), 2u);
    EXPECT_EQ(again[0].u, 0.0);
    EXPECT_NEAR(again[1].u, (4.5 - 2.25) / (8 - 2.25), 1e-12);
}

TEST(Contact, AGrazeIsAnIntervalOfItsOwn) {
    // The grazing cube of AGrazeIsAContact, then the floor: two starts.
    Scene scene;
    scene.add(testBox(Vec3(1, 10, 10)), at(Vec3(kRoot2 / 2 + 0.5, 0, 0)));
    scene.add(testBox(Vec3(20, 20, 1)), at(Vec3(0, 0, -3)));
    const Pose keys[] = {at(Vec3(0)), at(Vec3(0), axisAngle(Vec3(0, 0, 1), -kPi / 2)),
                         at(Vec3(0, 0, -3), axisAngle(Vec3(0, 0, 1), -kPi / 2))};
    const Polyscrew path(keys, false);
    ContactSolver solver;
    const std::vector<Contact> all = solver.allContacts(path, testBox(Vec3(1)), scene.set());
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[0].u, 0.25, 1e-7);
    EXPECT_EQ(all[0].obstacle, 0);
    // The floor's top z = -2.5 is reached when the centre is at -2: t = 2 / 3 on segment 1.
    EXPECT_NEAR(all[1].u, (1 + 2.0 / 3) / 2, 1e-12);
    EXPECT_EQ(all[1].obstacle, 1);
}

TEST(Contact, IsTheSameInAnyWorldFrame) {
    // Random cubes and spheres along random three-pose paths among random obstacles; mapping
    // every pose by one rigid transform G gives the same u, and the contact point moves by G.
    Random random(1205);
    const TriMesh shapes[] = {testBox(Vec3(1, 0.6, 0.4)), testIcosphere(0.5, 1)};
    int hits = 0;
    for (int i = 0; i < 120; ++i) {
        const TriMesh& object = shapes[i % 2];
        Scene scene;
        for (int j = 0; j < 3; ++j)
            scene.add(shapes[(i + j) % 2], random.pose(2.0));
        const Pose keys[] = {random.pose(3.0), random.pose(3.0), random.pose(3.0)};
        const Pose G = random.pose(10.0);
        Scene moved;
        for (std::size_t j = 0; j < scene.meshes.size(); ++j)
            moved.add(scene.meshes[j], G * scene.poses[j]);
        const Pose movedKeys[] = {G * keys[0], G * keys[1], G * keys[2]};
        const std::optional<Contact> a = first(keys, object, scene.set());
        const std::optional<Contact> b = first(movedKeys, object, moved.set());
        ASSERT_EQ(a.has_value(), b.has_value()) << "case " << i;
        if (!a) continue;
        ++hits;
        EXPECT_NEAR(a->u, b->u, 1e-9) << "case " << i;
        if (a->u > 0.0 && a->kind == b->kind && a->feature == b->feature) {
            EXPECT_NEAR(glm::length(G.transformPoint(a->point) - b->point), 0.0, 1e-8);
            EXPECT_NEAR(glm::length(G.transformVector(a->normal) - b->normal), 0.0, 1e-8);
        }
    }
    EXPECT_GT(hits, 35);
}

TEST(Contact, IsTheSameInAnyObjectFrame) {
    // The object's mesh given in another local frame H (positions mapped by H^-1, key poses by
    // * H) is the same motion of the same points: the same u and point.
    Random random(1208);
    const TriMesh shapes[] = {testBox(Vec3(1, 0.6, 0.4)), testIcosphere(0.5, 1)};
    int hits = 0;
    for (int i = 0; i < 160; ++i) {
        const TriMesh& object = shapes[i % 2];
        Scene scene;
        for (int j = 0; j < 3; ++j)
            scene.add(shapes[(i + j) % 2], random.pose(2.0));
        const Pose keys[] = {random.pose(3.0), random.pose(3.0)};
        const Pose H = random.pose(2.0);
        TriMesh reframed = object;
        for (Vec3& p : reframed.positions)
            p = H.inverseTransformPoint(p);
        const Pose reframedKeys[] = {keys[0] * H, keys[1] * H};
        const ObstacleSet set = scene.set();
        const std::optional<Contact> a = first(keys, object, set);
        const std::optional<Contact> b = first(reframedKeys, reframed, set);
        ASSERT_EQ(a.has_value(), b.has_value()) << "case " << i;
        if (!a) continue;
        ++hits;
        EXPECT_NEAR(a->u, b->u, 1e-9) << "case " << i;
        if (a->u > 0.0 && a->kind == b->kind && a->feature == b->feature) {
            EXPECT_NEAR(glm::length(a->point - b->point), 0.0, 1e-8);
        }
    }
    EXPECT_GT(hits, 20);
}

TEST(Contact, TheReportedPointIsOnTheObstacleAndStartsTheFirstInterval) {
    // The reported point is on the obstacle's surface, the normal is a unit vector, and
    // allContacts' first interval starts where firstContact says.
    Random random(1206);
    const TriMesh object = testIcosphere(0.5, 1);
    int checked = 0;
    for (int i = 0; i < 60; ++i) {
        Scene scene;
        scene.add(testBox(Vec3(1.5, 1.0, 0.8)), random.pose(1.5));
        const Pose keys[] = {random.pose(2.5), random.pose(2.5)};
        const Polyscrew path(keys, false);
        ContactSolver solver;
        const ObstacleSet set = scene.set();
        const std::optional<Contact> c = solver.firstContact(path, object, set);
        if (!c || c->u == 0.0) continue;
        ++checked;
        const std::vector<Contact> all = solver.allContacts(path, object, set);
        ASSERT_FALSE(all.empty());
        EXPECT_NEAR(all.front().u, c->u, 1e-12);
        // The point is within rounding of the obstacle's surface (inside its box, on a face).
        const Vec3 local = scene.poses[0].inverseTransformPoint(c->point);
        const double slack =
            std::max({std::abs(local.x) - 0.75, std::abs(local.y) - 0.5, std::abs(local.z) - 0.4});
        EXPECT_NEAR(slack, 0.0, 1e-9) << "case " << i;
        EXPECT_NEAR(glm::length(c->normal), 1.0, 1e-12);
    }
    EXPECT_GT(checked, 8);
}

TEST(Contact, DecoupledPathsAreNotScrews) {
    const ObstacleSet floor = floorScene().set();
    const Pose keys[] = {at(Vec3(0, 0, 3)), at(Vec3(0, 0, -2))};
    const Polyscrew path(keys, false, Interpolation::Decoupled);
    ContactSolver solver;
    EXPECT_FALSE(solver.firstContact(path, testBox(Vec3(1)), floor));
    EXPECT_TRUE(solver.allContacts(path, testBox(Vec3(1)), floor).empty());
}

TEST(Contact, ARepeatedQueryAllocatesNothing) {
    Scene scene;
    scene.add(testIcosphere(1.0, 2), at(Vec3(0)));
    scene.add(testBox(Vec3(20, 20, 1)), at(Vec3(0, 0, -3)));
    const ObstacleSet set = scene.set();
    const TriMesh object = testIcosphere(0.5, 2);
    const Pose keys[] = {at(Vec3(-4, 0, 0.2)), at(Vec3(0, 1, 0.5)), at(Vec3(4, 0, 0))};
    const Polyscrew path(keys, false);
    ContactSolver solver;
    const std::optional<Contact> warm = solver.firstContact(path, object, set);
    ASSERT_TRUE(warm);
    const Pose missKeys[] = {at(Vec3(-4, 0, 5)), at(Vec3(0, 3, 5)), at(Vec3(4, 0, 5))};
    const Polyscrew miss(missKeys, false);
    solver.firstContact(miss, object, set);
    motionlab::test::AllocationScope scope;
    const std::optional<Contact> again = solver.firstContact(path, object, set);
    const std::optional<Contact> none = solver.firstContact(miss, object, set);
    EXPECT_EQ(scope.count(), 0u);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->u, warm->u);
    EXPECT_FALSE(none);
}

namespace {

// The first contact of one screw from every pair of features, with no broad phase: the
// moving vertices against every obstacle triangle, every obstacle vertex against every moving
// triangle on the inverse screw, every pair of edges. Returns t, or 2 for none.
double bruteForceFirst(const Screw& screw, const TriMesh& object, const Scene& scene) {
    double best = 2.0;
    Screw inverse = screw;  // D(-t): the twist negated
    inverse.omega = -screw.omega;
    inverse.v = -screw.v;
    inverse.axisDirection = -screw.axisDirection;
    const auto world = [&](const Vec3& local) { return screw.start.transformPoint(local); };
    for (std::size_t j = 0; j < scene.meshes.size(); ++j) {
        const TriMesh& mesh = scene.meshes[j];
        const auto obstacle = [&](std::int32_t v) {
            return scene.poses[j].transformPoint(mesh.positions[static_cast<std::size_t>(v)]);
        };
        for (const auto& tri : mesh.triangles) {
            const Vec3 a = obstacle(tri[0]), b = obstacle(tri[1]), c = obstacle(tri[2]);
            const Vec3 n = glm::normalize(glm::cross(b - a, c - a));
            for (const Vec3& p : object.positions) {
                double roots[16];
                const HelixPlaneFunction f = helixPlaneFunction(screw, world(p), n, glm::dot(n, a));
                const int count = std::min(helixPlaneRoots(f, 0.0, 1.0, roots), 16);
                for (int r = 0; r < count && roots[r] < best; ++r)
                    if (detail::pointInTriangle(screw.movePoint(world(p), roots[r]), a, b, c)) {
                        best = roots[r];
                        break;
                    }
            }
        }
        for (const auto& tri : object.triangles) {
            const Vec3 a = world(object.positions[tri[0]]), b = world(object.positions[tri[1]]),
                       c = world(object.positions[tri[2]]);
            const Vec3 n = glm::normalize(glm::cross(b - a, c - a));
            for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
                const Vec3 y = obstacle(static_cast<std::int32_t>(v));
                double roots[16];
                const HelixPlaneFunction f = helixPlaneFunction(inverse, y, n, glm::dot(n, a));
                const int count = std::min(helixPlaneRoots(f, 0.0, 1.0, roots), 16);
                for (int r = 0; r < count && roots[r] < best; ++r)
                    if (detail::pointInTriangle(inverse.movePoint(y, roots[r]), a, b, c)) {
                        best = roots[r];
                        break;
                    }
            }
        }
        const detail::ScrewRates rates = detail::screwRates(screw);
        for (const auto& e : object.edges) {
            const detail::HelixArc a0 = detail::helixArc(rates, world(object.positions[e[0]]));
            const detail::HelixArc a1 = detail::helixArc(rates, world(object.positions[e[1]]));
            for (const auto& s : mesh.edges) {
                const Vec3 p = obstacle(s[0]), q = obstacle(s[1]);
                const detail::EdgeEdgeFunction g = detail::edgeEdgeFunction(a0, a1, rates.b, p, q);
                detail::forEachEdgeEdgeRoot(g, 0.0, std::min(best, 1.0), [&](double t) {
                    const Vec3 A0 = a0.at(rates.b, t), A1 = a1.at(rates.b, t);
                    if (glm::length(glm::cross(A1 - A0, q - p)) <=
                        1e-9 * glm::length(A1 - A0) * glm::length(q - p))
                        return true;
                    Vec3 point;
                    if (!detail::segmentsMeet(A0, A1, p, q, 1e-9 * 20.0, point)) return true;
                    best = std::min(best, t);
                    return false;
                });
            }
        }
    }
    return best;
}

}  // namespace

TEST(Contact, TheBroadPhaseDropsNoContact) {
    // Random screws of random boxes and spheres among random obstacles: the solver's first
    // contact is the first of every pair of features tested without any culling.
    Random random(1207);
    const TriMesh shapes[] = {testBox(Vec3(1, 0.6, 0.4)), testIcosphere(0.5, 1)};
    int hits = 0;
    for (int i = 0; i < 100; ++i) {
        const TriMesh& object = shapes[i % 2];
        Scene scene;
        for (int j = 0; j < 3; ++j)
            scene.add(shapes[(i + j + 1) % 2], random.pose(1.2));
        const Screw screw = makeScrew(random.pose(3.0), random.pose(3.0));
        ContactSolver solver;
        const ObstacleSet set = scene.set();
        const std::optional<Contact> c = solver.firstContact(screw, object, set);
        const double reference = bruteForceFirst(screw, object, scene);
        if (c && c->t == 0.0) continue;  // starts overlapping: the brute force looks for touches
        ASSERT_EQ(c.has_value(), reference <= 1.0) << "case " << i << " reference " << reference;
        if (!c) continue;
        ++hits;
        EXPECT_NEAR(c->t, reference, 1e-12) << "case " << i;
    }
    EXPECT_GT(hits, 15);
}

TEST(Contact, ThreadsDoNotChangeTheResult) {
    // Enough items for the windows to be shared between threads.
    Scene scene;
    scene.add(testIcosphere(1.0, 3), at(Vec3(0)));
    scene.add(testBox(Vec3(20, 20, 1)), at(Vec3(0, 0, -2.5)));
    const TriMesh object = testIcosphere(0.7, 4);
    const ObstacleSet set = scene.set();
    const Pose keys[] = {at(Vec3(-4, 0.5, 0.3)), at(Vec3(0, 1.2, 0.5), axisAngle(Vec3(1, 2, 3), 1)),
                         at(Vec3(4, 0, -1.4), axisAngle(Vec3(3, 1, 0), 2))};
    const Polyscrew path(keys, false);
    ContactSolver one, two;
    two.setThreadCount(2);
    const std::optional<Contact> a = one.firstContact(path, object, set);
    const std::optional<Contact> b = two.firstContact(path, object, set);
    ASSERT_TRUE(a);
    ASSERT_TRUE(b);
    EXPECT_EQ(a->u, b->u);
    EXPECT_EQ(a->kind, b->kind);
    EXPECT_EQ(a->feature, b->feature);
    const std::vector<Contact> allOne = one.allContacts(path, object, set);
    const std::vector<Contact> allTwo = two.allContacts(path, object, set);
    ASSERT_EQ(allOne.size(), allTwo.size());
    ASSERT_GE(allOne.size(), 2u);
    for (std::size_t i = 0; i < allOne.size(); ++i) {
        EXPECT_EQ(allOne[i].u, allTwo[i].u);
        EXPECT_EQ(allOne[i].kind, allTwo[i].kind);
        EXPECT_EQ(allOne[i].feature, allTwo[i].feature);
    }
}

TEST(Contact, TheShippedShapesMeetInClosedForm) {
    // makeIcosphere falling onto a makeBox floor: its lowest vertex reaches the floor's top
    // when the centre, going from z = 3 to z = -1, has come down to -min z.
    const TriMesh sphere = makeIcosphere(0.5, 2);
    double lowest = 0.0;
    for (const Vec3& p : sphere.positions)
        lowest = std::min(lowest, p.z);
    Scene scene;
    scene.add(makeBox(Vec3(20, 20, 1)), at(Vec3(0, 0, -0.5)));
    const Pose keys[] = {at(Vec3(0.1, 0.2, 3)), at(Vec3(0.1, 0.2, -1))};
    const std::optional<Contact> c = first(keys, sphere, scene.set());
    ASSERT_TRUE(c);
    EXPECT_NEAR(c->u, (3 + lowest) / 4, 1e-12);
    EXPECT_NEAR(c->point.z, 0.0, 1e-12);
    EXPECT_NEAR(c->normal.z, 1.0, 1e-15);
}

TEST(Contact, NonFiniteCoordinatesGiveNoContact) {
    // An object with a NaN vertex has no contact; an obstacle with an infinite vertex is left
    // out, so a path past it does not touch it.
    const ObstacleSet floor = floorScene().set();
    TriMesh box = testBox(Vec3(1));
    box.positions[3] = Vec3(std::nan(""), 0, 0);
    const Pose above[] = {at(Vec3(0, 0, 5)), at(Vec3(3, 0, 4))};
    EXPECT_FALSE(first(above, box, floor));
    Scene scene;
    TriMesh bad = testBox(Vec3(1));
    bad.positions[0] = Vec3(std::numeric_limits<double>::infinity(), 0, 0);
    scene.add(bad, at(Vec3(0, 0, 0)));
    const Pose far[] = {at(Vec3(0, 0, 5)), at(Vec3(0, 3, 5))};
    EXPECT_FALSE(first(far, testBox(Vec3(1)), scene.set()));
}

TEST(Contact, ASegmentThatDoesNotMoveChangesNothing) {
    // The slabs' cube of AllContactsListsEachIntervalsStartInOrder, held still for one segment
    // first: the same starts, in the u of a three-pose path.
    Scene scene;
    scene.add(testBox(Vec3(0.5, 4, 4)), at(Vec3(2.25, 0, 0)));
    scene.add(testBox(Vec3(0.5, 4, 4)), at(Vec3(5.25, 0, 0)));
    const ObstacleSet slabs = scene.set();
    const Pose keys[] = {at(Vec3(0)), at(Vec3(0)), at(Vec3(8, 0, 0))};
    const Polyscrew path(keys, false);
    ContactSolver solver;
    const std::vector<Contact> all = solver.allContacts(path, testBox(Vec3(1)), slabs);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_NEAR(all[0].u, 0.5 + 0.5 * 1.5 / 8, 1e-12);
    EXPECT_EQ(all[0].segment, 1);
    EXPECT_NEAR(all[1].u, 0.5 + 0.5 * 4.5 / 8, 1e-12);
    // Held still inside the first slab, then out through the second: 0, then the second slab.
    const Pose inside[] = {at(Vec3(2.25, 0, 0)), at(Vec3(2.25, 0, 0)), at(Vec3(8, 0, 0))};
    const std::vector<Contact> again =
        solver.allContacts(Polyscrew(inside, false), testBox(Vec3(1)), slabs);
    ASSERT_EQ(again.size(), 2u);
    EXPECT_EQ(again[0].u, 0.0);
    EXPECT_NEAR(again[1].u, 0.5 + 0.5 * (4.5 - 2.25) / (8 - 2.25), 1e-12);
}

TEST(Contact, EdgesThatStayCoplanarAreOneTouchNotThousands) {
    // The edge-edge function of a moving edge that stays in the plane of a static one is zero
    // throughout: one root at the start of the window, however finely it is split.
    const Screw slide = makeScrew(at(Vec3(0)), at(Vec3(1, 0, 0)));
    const detail::ScrewRates rates = detail::screwRates(slide);
    const detail::HelixArc a0 = detail::helixArc(rates, Vec3(0, 0, 0));
    const detail::HelixArc a1 = detail::helixArc(rates, Vec3(0, 1, 0));
    const detail::EdgeEdgeFunction g =
        detail::edgeEdgeFunction(a0, a1, rates.b, Vec3(0.5, -1, 0), Vec3(0.5, 2, 0));
    std::vector<double> roots;
    detail::forEachEdgeEdgeRoot(g, 0.0, 1.0, [&](double t) {
        roots.push_back(t);
        return true;
    });
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_EQ(roots[0], 0.0);
    // A crossing that is not coplanar still has its one root: the edge lifted by 1 across a
    // static edge at height 0.5, moving up through it.
    const Screw lift = makeScrew(at(Vec3(0)), at(Vec3(0, 0, 1)));
    const detail::ScrewRates up = detail::screwRates(lift);
    const detail::EdgeEdgeFunction h = detail::edgeEdgeFunction(
        detail::helixArc(up, Vec3(0, -1, 0)), detail::helixArc(up, Vec3(0, 1, 0)), up.b,
        Vec3(-1, 0, 0.5), Vec3(1, 0, 0.5));
    roots.clear();
    detail::forEachEdgeEdgeRoot(h, 0.0, 1.0, [&](double t) {
        roots.push_back(t);
        return true;
    });
    ASSERT_EQ(roots.size(), 1u);
    EXPECT_NEAR(roots[0], 0.5, 1e-12);
}
