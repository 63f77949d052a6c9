// Exact collision prediction under screw motions (docs/contact.md): the first time at which a
// moving triangle mesh touches a static one, found from the closed-form trajectories of its
// vertices (helices), with vertex-face, face-vertex and edge-edge roots.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "geometry/mesh.h"
#include "math/pose.h"
#include "math/types.h"
#include "motion/polyscrew.h"
#include "motion/screw.h"

namespace motionlab {

enum class ContactKind {
    VertexFace,  // a moving vertex on an obstacle face
    FaceVertex,  // an obstacle vertex on a moving face
    EdgeEdge,    // a moving edge across an obstacle edge
};
// "vertex-face", "face-vertex", "edge-edge".
const char* contactKindName(ContactKind kind);

struct Contact {
    double u = 0.0;   // the motion's global parameter (as Polyscrew::evaluate takes it)
    int segment = 0;  // the segment k, u = (k + t) / m
    double t = 0.0;   // the parameter within the segment, in [0, 1]
    ContactKind kind = ContactKind::VertexFace;
    int obstacle = 0;  // index in the obstacle list
    // VertexFace: (moving vertex, obstacle triangle); FaceVertex: (moving triangle, obstacle
    // vertex); EdgeEdge: (moving edge, obstacle edge), indices into TriMesh::edges.
    std::array<int, 2> feature{0, 0};
    Vec3 point{0.0};   // world contact point at t
    Vec3 normal{0.0};  // world unit normal: of the face touched, or the two edges' cross product
};

// The static obstacles, in world coordinates, with a bounding volume hierarchy over their
// triangles. Build once, query many times.
class ObstacleSet {
  public:
    ObstacleSet() = default;
    // meshes[j] placed at poses[j].
    void assign(std::span<const TriMesh> meshes, std::span<const Pose> poses);
    int obstacleCount() const { return static_cast<int>(obstacles_.size()); }
    const TriMesh& worldMesh(int obstacle) const { return obstacles_[obstacle]; }

  private:
    friend class ContactSolver;
    std::vector<TriMesh> obstacles_;  // world coordinates
    // BVH storage (implementation-defined; flat arrays).
    struct Node {
        Box3 box;
        int first = 0;  // leaf: first primitive; inner: left child
        int count = 0;  // leaf: primitive count (> 0); inner: 0
    };
    std::vector<Node> nodes_;
    std::vector<std::array<int, 2>> triangleRefs_;  // (obstacle, triangle), in BVH order
};

struct ContactOptions {
    // When true, every contact interval's start is reported in order, not only the first.
    bool all = false;
};

// Finds contacts of object (in its own coordinates) moving along path with the obstacles.
// Reuses its buffers: a second query of the same size allocates nothing.
class ContactSolver {
  public:
    // The first contact along the whole path (segments in order), or none. A path that starts
    // touching reports u = 0; a grazing touch (a double root) counts as contact. path must use
    // Interpolation::Screw.
    std::optional<Contact> firstContact(const Polyscrew& path, const TriMesh& object,
                                        const ObstacleSet& obstacles);
    // Every contact interval's start, in order of u.
    std::vector<Contact> allContacts(const Polyscrew& path, const TriMesh& object,
                                     const ObstacleSet& obstacles);
    // One screw only (t in [0, 1]); segment and u of the result are 0 and t.
    std::optional<Contact> firstContact(const Screw& screw, const TriMesh& object,
                                        const ObstacleSet& obstacles);

  private:
    // Workspace (implementation-defined).
    std::vector<Box3> vertexArcBoxes_;
    std::vector<int> stack_;
};

// [SECTION] The root finder, exposed for tests.

// f(t) = A + B t + C cos(b t + c), the signed distance of a helix point to a plane.
struct HelixPlaneFunction {
    double A = 0.0, B = 0.0, C = 0.0, b = 0.0, c = 0.0;
    double operator()(double t) const;
    double derivative(double t) const;
};
// f for the point p (world, at t = 0) moved by screw, against the plane n.X = h (n unit).
HelixPlaneFunction helixPlaneFunction(const Screw& screw, const Vec3& p, const Vec3& n, double h);
// Every root of f in [t0, t1] in increasing order, each to 1e-12 in t, written to out (at most
// out.size()); returns how many there are (which may exceed out.size()). Double roots (tangency)
// are reported once. Allocates nothing.
int helixPlaneRoots(const HelixPlaneFunction& f, double t0, double t1, std::span<double> out);

}  // namespace motionlab
