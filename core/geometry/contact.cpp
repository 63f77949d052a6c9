#include "geometry/contact.h"

namespace motionlab {

// STUB: implemented by the contact part (issue 12).
const char* contactKindName(ContactKind kind) {
    switch (kind) {
        case ContactKind::VertexFace:
            return "vertex-face";
        case ContactKind::FaceVertex:
            return "face-vertex";
        case ContactKind::EdgeEdge:
            return "edge-edge";
    }
    return "?";
}
void ObstacleSet::assign(std::span<const TriMesh>, std::span<const Pose>) {}
std::optional<Contact> ContactSolver::firstContact(const Polyscrew&, const TriMesh&,
                                                   const ObstacleSet&) {
    return {};
}
std::vector<Contact> ContactSolver::allContacts(const Polyscrew&, const TriMesh&,
                                                const ObstacleSet&) {
    return {};
}
std::optional<Contact> ContactSolver::firstContact(const Screw&, const TriMesh&,
                                                   const ObstacleSet&) {
    return {};
}
double HelixPlaneFunction::operator()(double) const {
    return 0.0;
}
double HelixPlaneFunction::derivative(double) const {
    return 0.0;
}
HelixPlaneFunction helixPlaneFunction(const Screw&, const Vec3&, const Vec3&, double) {
    return {};
}
int helixPlaneRoots(const HelixPlaneFunction&, double, double, std::span<double>) {
    return 0;
}

}  // namespace motionlab
