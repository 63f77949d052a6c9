// How often FCL's continuous collision and this project's ContactSolver find the first contact,
// and how far their u is from the independent reference (dense sampling with an exact triangle
// overlap test, then bisection: tests/support/contact_reference.h), on seeded random boxes and
// spheres moving among boxes along single screws and along polyscrews (FCL segment by segment).
// Also how far FCL's screw motion (fcl::ScrewMotion) is from the screw between the same poses.
// Prints Markdown tables for docs/benchmarks.md. Times are in contact_fcl_bench.
//
//   contact_fcl_compare [CASES]    (default 200 per group)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "contact_fcl.h"
#include "geometry/contact.h"
#include "motion/polyscrew.h"
#include "support/contact_reference.h"

using namespace motionlab;
using namespace motionlab::bench;

namespace {

// One row's counts over a group of cases.
struct Row {
    std::string name;
    int found = 0;     // cases where the reference touches and the method reports a contact
    int missed = 0;    // the reference touches, the method reports none
    int spurious = 0;  // the reference finds no touch, the method reports one
    std::vector<double> errors;        // |u - u_reference| where both touch
    std::vector<double> errorsVsOurs;  // |u - u_ours| where both touch

    void add(const std::optional<double>& u, const std::optional<double>& reference,
             const std::optional<double>& ours) {
        if (reference && u) {
            ++found;
            errors.push_back(std::abs(*u - *reference));
        } else if (reference) {
            ++missed;
        } else if (u) {
            ++spurious;
        }
        if (u && ours) errorsVsOurs.push_back(std::abs(*u - *ours));
    }
};

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void printRows(const char* title, int cases, int touching, const std::vector<Row>& rows) {
    std::printf("\n%s: %d cases, %d touch in the reference\n\n", title, cases, touching);
    std::printf(
        "| method | found | missed | contact where none | median error in u | 95th "
        "percentile | max | median |u - u_ours| |\n| --- | --- | --- | --- | --- | --- | --- | "
        "--- |\n");
    for (const Row& r : rows)
        std::printf("| %s | %d | %d | %d | %.2g | %.2g | %.2g | %.2g |\n", r.name.c_str(), r.found,
                    r.missed, r.spurious, quantile(r.errors, 0.5), quantile(r.errors, 0.95),
                    quantile(r.errors, 1.0), quantile(r.errorsVsOurs, 0.5));
}

// The largest distance between FCL's screw motion and the screw (Polyscrew::evaluateSegment) at
// t = 0.1, 0.2, .., 1 over every segment: position, and the largest difference of a frame axis (a
// unit vector: about the angle between them, in radians).
void screwMotionDeviation(const test::ContactCase& c, double& position, double& angle) {
    const Polyscrew path(c.keyPoses, false);
    for (int k = 0; k < path.segmentCount(); ++k) {
        const fcl::ScrewMotion<double> motion(toFcl(c.keyPoses[k]), toFcl(c.keyPoses[k + 1]));
        for (int i = 1; i <= 10; ++i) {
            const double t = i / 10.0;
            motion.integrate(t);
            fcl::Transform3d tf;
            motion.getCurrentTransform(tf);
            const Pose p = path.evaluateSegment(k, t);
            const Vec3 O(tf.translation()[0], tf.translation()[1], tf.translation()[2]);
            position = std::max(position, glm::length(O - p.O));
            const Vec3 axes[3] = {p.I, p.J, p.K};
            for (int a = 0; a < 3; ++a) {
                const Vec3 f(tf.linear()(0, a), tf.linear()(1, a), tf.linear()(2, a));
                angle = std::max(angle, glm::length(f - axes[a]));
            }
        }
    }
}

void runGroup(const char* title, std::uint64_t seed, int cases, int keyPoses) {
    test::Random random(seed);
    std::vector<Row> rows;
    // FCL's primitives are split by the moving shape: its box is our box, its sphere is the true
    // sphere, which our icosphere is inscribed in (so it touches a little earlier).
    rows.emplace_back().name = "this project (ContactSolver)";
    std::vector<std::size_t> boxRow, sphereRow;  // the row of each method, by moving shape
    for (const FclMethod m : kFclMethods) {
        const std::string name(fclMethodName(m));
        boxRow.push_back(rows.size());
        if (m == FclMethod::ScrewCAPrimitives) {
            rows.emplace_back().name = name + ", box objects";
            rows.emplace_back().name = name + ", sphere objects";
            sphereRow.push_back(rows.size() - 1);
        } else {
            rows.emplace_back().name = name;
            sphereRow.push_back(rows.size() - 1);
        }
    }
    ContactSolver solver;
    int touching = 0, caMisses = 0, caMissesSeenByFcl = 0;
    double position = 0.0, angle = 0.0;
    for (int n = 0; n < cases; ++n) {
        const test::ContactCase c = test::randomContactCase(random, keyPoses, true);
        const TriMesh object = c.object.mesh();
        std::vector<TriMesh> meshes;
        std::vector<test::RefObstacle> reference;
        for (std::size_t j = 0; j < c.obstacles.size(); ++j) {
            meshes.push_back(c.obstacles[j].mesh());
            reference.push_back(test::referenceObstacle(meshes.back(), c.obstaclePoses[j]));
        }
        const Polyscrew path(c.keyPoses, false);
        std::optional<double> truth;
        if (const auto r = test::referenceFirstContact(path, object, reference, 1000)) truth = r->u;
        touching += truth ? 1 : 0;
        ObstacleSet obstacles;
        obstacles.assign(meshes, c.obstaclePoses);
        std::optional<double> ours;
        if (const auto contact = solver.firstContact(path, object, obstacles)) ours = contact->u;
        rows[0].add(ours, truth, ours);
        const FclCase f = fclCase(c);
        for (std::size_t m = 0; m < kFclMethods.size(); ++m) {
            const std::optional<double> u = fclFirstContact(f, kFclMethods[m]);
            rows[c.object.box ? boxRow[m] : sphereRow[m]].add(u, truth, ours);
            // A miss of conservative advancement on meshes: does FCL's own discrete test see
            // the overlap a little after the reference's contact?
            if (kFclMethods[m] != FclMethod::ScrewCA || u || !truth) continue;
            ++caMisses;
            const fcl::Transform3d after = toFcl(path.evaluate(std::min(1.0, *truth + 1e-3)));
            bool overlapping = false;
            for (std::size_t j = 0; j < f.obstacleMeshes.size(); ++j) {
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                overlapping = overlapping ||
                              fcl::collide(f.objectMesh.get(), after, f.obstacleMeshes[j].get(),
                                           f.obstaclePoses[j], request, result) > 0;
            }
            caMissesSeenByFcl += overlapping ? 1 : 0;
        }
        screwMotionDeviation(c, position, angle);
    }
    printRows(title, cases, touching, rows);
    std::printf(
        "\nCCDM_SCREW + conservative advancement on meshes missed %d contacts; at u = reference + "
        "0.001, FCL's own discrete collide() finds the overlap in %d of them\n",
        caMisses, caMissesSeenByFcl);
    std::printf(
        "\nfcl::ScrewMotion against the screw between the same poses, t = 0.1 .. 1: largest "
        "position difference %.3g, largest frame-axis difference %.3g\n",
        position, angle);
}

}  // namespace

int main(int argc, char** argv) {
    const int cases = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
    runGroup("Single screws (boxes and spheres against boxes)", 2026, cases, 2);
    runGroup("Polyscrews of 2 to 4 key poses, FCL segment by segment", 2027, cases, 0);
    return 0;
}
