// FCL (the Flexible Collision Library, Debian's libfcl-dev 0.7) on the contact cases of
// tests/support/contact_reference.h: its continuous collision (fcl::continuousCollide) with a
// screw or linear motion and its naive or conservative-advancement solver, run on each segment
// of a polyscrew in order, for the comparison in docs/benchmarks.md ("Contact: compared with
// FCL"). Only bench/ uses FCL; core/ does not.
#pragma once

#include <fcl/fcl.h>

#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "support/contact_reference.h"

namespace motionlab::bench {

inline fcl::Transform3d toFcl(const Pose& pose) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    for (int c = 0; c < 3; ++c) {
        tf.linear()(c, 0) = pose.I[c];
        tf.linear()(c, 1) = pose.J[c];
        tf.linear()(c, 2) = pose.K[c];
        tf.translation()[c] = pose.O[c];
    }
    return tf;
}

// The triangle mesh as an FCL mesh: a BVH of OBBRSS volumes, FCL's usual choice, which both its
// discrete collision (what CCDC_NAIVE samples) and its conservative advancement take for a pair
// of meshes. (With RSS volumes the discrete test was about 100 times slower here.)
inline std::shared_ptr<fcl::CollisionGeometryd> fclMesh(const TriMesh& mesh) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> points;
    for (const Vec3& p : mesh.positions)
        points.emplace_back(p.x, p.y, p.z);
    std::vector<fcl::Triangle> triangles;
    for (const auto& t : mesh.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
    model->addSubModel(points, triangles);
    model->endModel();
    return model;
}

// FCL's own primitive: a box of the same sides, or a true sphere (not an icosphere).
inline std::shared_ptr<fcl::CollisionGeometryd> fclPrimitive(const test::RefShape& shape) {
    if (shape.box) return std::make_shared<fcl::Boxd>(shape.size.x, shape.size.y, shape.size.z);
    return std::make_shared<fcl::Sphered>(shape.radius);
}

// The rows of the comparison.
enum class FclMethod {
    ScrewNaiveDefault,  // CCDM_SCREW, CCDC_NAIVE, the default request (10 samples)
    ScrewNaive1000,     // CCDM_SCREW, CCDC_NAIVE, 1000 samples
    ScrewCA,            // CCDM_SCREW, CCDC_CONSERVATIVE_ADVANCEMENT, meshes
    ScrewCAPrimitives,  // CCDM_SCREW, CCDC_CONSERVATIVE_ADVANCEMENT, FCL's box and sphere
    LinearNaive1000,    // CCDM_LINEAR, CCDC_NAIVE, 1000 samples
    LinearCA,           // CCDM_LINEAR, CCDC_CONSERVATIVE_ADVANCEMENT, meshes
};
inline constexpr std::array<FclMethod, 6> kFclMethods{
    FclMethod::ScrewNaiveDefault, FclMethod::ScrewNaive1000,  FclMethod::ScrewCA,
    FclMethod::ScrewCAPrimitives, FclMethod::LinearNaive1000, FclMethod::LinearCA};

inline std::string_view fclMethodName(FclMethod method) {
    switch (method) {
        case FclMethod::ScrewNaiveDefault:
            return "FCL CCDM_SCREW + CCDC_NAIVE (default: 10 samples)";
        case FclMethod::ScrewNaive1000:
            return "FCL CCDM_SCREW + CCDC_NAIVE (1000 samples)";
        case FclMethod::ScrewCA:
            return "FCL CCDM_SCREW + CCDC_CONSERVATIVE_ADVANCEMENT (meshes)";
        case FclMethod::ScrewCAPrimitives:
            return "FCL CCDM_SCREW + CCDC_CONSERVATIVE_ADVANCEMENT (FCL box, sphere)";
        case FclMethod::LinearNaive1000:
            return "FCL CCDM_LINEAR + CCDC_NAIVE (1000 samples)";
        case FclMethod::LinearCA:
            return "FCL CCDM_LINEAR + CCDC_CONSERVATIVE_ADVANCEMENT (meshes)";
    }
    return "?";
}

inline fcl::ContinuousCollisionRequestd fclRequest(FclMethod method) {
    fcl::ContinuousCollisionRequestd request;
    const bool screw = method == FclMethod::ScrewNaiveDefault ||
                       method == FclMethod::ScrewNaive1000 || method == FclMethod::ScrewCA ||
                       method == FclMethod::ScrewCAPrimitives;
    request.ccd_motion_type = screw ? fcl::CCDM_SCREW : fcl::CCDM_LINEAR;
    const bool naive = method == FclMethod::ScrewNaiveDefault ||
                       method == FclMethod::ScrewNaive1000 || method == FclMethod::LinearNaive1000;
    request.ccd_solver_type = naive ? fcl::CCDC_NAIVE : fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
    if (method == FclMethod::ScrewNaive1000 || method == FclMethod::LinearNaive1000) {
        request.num_max_iterations = 1000;
        request.toc_err = 1e-3;
    }
    return request;
}

// A case's geometry in FCL, built once.
struct FclCase {
    std::shared_ptr<fcl::CollisionGeometryd> objectMesh, objectPrimitive;
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> obstacleMeshes, obstaclePrimitives;
    std::vector<fcl::Transform3d> obstaclePoses;
    std::vector<fcl::Transform3d> keyPoses;
};

inline FclCase fclCase(const test::ContactCase& c) {
    FclCase f;
    f.objectMesh = fclMesh(c.object.mesh());
    f.objectPrimitive = fclPrimitive(c.object);
    for (std::size_t j = 0; j < c.obstacles.size(); ++j) {
        f.obstacleMeshes.push_back(fclMesh(c.obstacles[j].mesh()));
        f.obstaclePrimitives.push_back(fclPrimitive(c.obstacles[j]));
        f.obstaclePoses.push_back(toFcl(c.obstaclePoses[j]));
    }
    for (const Pose& p : c.keyPoses)
        f.keyPoses.push_back(toFcl(p));
    return f;
}

// The first contact as FCL finds it: each segment of the polyscrew in order (FCL's motion from
// key pose k to k + 1 against every obstacle, which stays put), the earliest time of contact on
// the first segment with one, as the global u = (k + toc) / m. Nothing when FCL finds none.
inline std::optional<double> fclFirstContact(const FclCase& f, FclMethod method) {
    const fcl::ContinuousCollisionRequestd request = fclRequest(method);
    const bool primitives = method == FclMethod::ScrewCAPrimitives;
    const int m = static_cast<int>(f.keyPoses.size()) - 1;
    for (int k = 0; k < m; ++k) {
        std::optional<double> toc;
        for (std::size_t j = 0; j < f.obstaclePoses.size(); ++j) {
            fcl::ContinuousCollisionResultd result;
            fcl::continuousCollide(
                (primitives ? f.objectPrimitive : f.objectMesh).get(), f.keyPoses[k],
                f.keyPoses[k + 1],
                (primitives ? f.obstaclePrimitives[j] : f.obstacleMeshes[j]).get(),
                f.obstaclePoses[j], f.obstaclePoses[j], request, result);
            if (result.is_collide && (!toc || result.time_of_contact < *toc))
                toc = result.time_of_contact;
        }
        if (toc) return (k + *toc) / m;
    }
    return std::nullopt;
}

}  // namespace motionlab::bench
