// The contact solver (docs/contact.md): for each screw segment, every moving vertex's helix
// against the obstacle planes (vertex-face), every obstacle vertex on the inverse screw against
// the moving faces (face-vertex) and every moving edge against the obstacle edges (edge-edge),
// each pair proposed by the broad phase (helix arc boxes against the obstacles' hierarchies).
//
// [SECTION] Events     where the scan of a screw sends what it finds
// [SECTION] Scan       one screw: vertex-face, face-vertex, edge-edge
// [SECTION] Overlap    the static test at the start of a motion
// [SECTION] Queries    firstContact and allContacts
#include "geometry/contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/contact_detail.h"

namespace motionlab {

using detail::grow;
using detail::HelixArc;
using detail::overlap;

namespace {

// Closest distances below this fraction of the scene's size count as touching.
constexpr double kDistanceTolerance = 1e-9;
// Edges whose directions are closer to parallel than this sine are left to the vertex tests.
constexpr double kParallelSine = 1e-9;

double sign(double x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// The side of zero a function came from before its root at t: against its slope, or, at a
// tangency, the side its curvature turns back to. 0 when neither tells.
double sideBefore(double slope, double curvature) {
    if (slope != 0.0) return -sign(slope);
    return sign(curvature);
}

double boxScale(const Box3& box) {
    if (box.empty()) return 0.0;
    const Vec3 a = glm::abs(box.lo), b = glm::abs(box.hi);
    return std::max({a.x, a.y, a.z, b.x, b.y, b.z});
}

}  // namespace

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

// [SECTION] Events

struct ContactSolver::Sink {
    bool all = false;
    double tMax = 1.0;  // events after it are not wanted
    std::optional<Contact> first;
    std::vector<Contact>* events = nullptr;

    // Whether the scan should go on looking at later roots of the same pair.
    bool offer(const Contact& c) {
        if (all) {
            events->push_back(c);
            return true;
        }
        // A later kind at the same time (within the roots' tolerance) does not replace an
        // earlier one, so that simultaneous touches report the same kind on every platform.
        if (!first || c.t < first->t - detail::kRootTolerance) {
            first = c;
            tMax = c.t;
        }
        return false;
    }
};

// [SECTION] Scan

std::span<const std::array<std::int32_t, 2>> ContactSolver::objectEdges(const TriMesh& object) {
    if (!object.edges.empty() || object.triangles.empty()) return object.edges;
    detail::deriveEdges(object.triangles, derivedEdges_);
    return derivedEdges_;
}

unsigned ContactSolver::subintervalMask(std::span<const std::int32_t> vertices,
                                        const Box3& box) const {
    constexpr int kSub = kSubintervals;
    unsigned mask = 0;
    for (int k = 0; k < kSub; ++k) {
        Box3 sub;
        for (const std::int32_t v : vertices) {
            const auto i = static_cast<std::size_t>(v);
            const MovingVertex& m = moving_[i];
            const Vec3& a = samples_[i * (kSub + 1) + static_cast<std::size_t>(k)];
            const Vec3& c = samples_[i * (kSub + 1) + static_cast<std::size_t>(k) + 1];
            const Vec3 advance = m.axial * (1.0 / kSub);
            Box3 arc;
            grow(arc, a);
            grow(arc, c);
            grow(arc, a + advance);
            grow(arc, c - advance);
            detail::inflate(arc, m.subInflation);
            grow(sub, arc);
        }
        if (overlap(sub, box)) mask |= 1u << k;
    }
    return mask;
}

namespace {

// The span of t in [0, tMax] that the set bits of mask cover (sub-interval k is
// [k/8, (k+1)/8]); false when none does.
bool maskHull(unsigned mask, int subintervals, double tMax, double& t0, double& t1) {
    if (mask == 0) return false;
    int first = 0, last = subintervals - 1;
    while (!(mask & (1u << first)))
        ++first;
    while (!(mask & (1u << last)))
        --last;
    t0 = static_cast<double>(first) / subintervals;
    t1 = std::min(tMax, static_cast<double>(last + 1) / subintervals);
    return t0 <= t1;
}

}  // namespace

void ContactSolver::scanScrew(const Screw& screw, const TriMesh& object,
                              const ObstacleSet& obstacles, Sink& sink) {
    if (obstacles.triangleNodes_.empty() || object.positions.empty()) return;
    const detail::ScrewRates rates = detail::screwRates(screw);
    const double b = rates.b;
    const std::size_t n = object.positions.size();
    constexpr int kSub = kSubintervals;
    moving_.resize(n);
    samples_.resize(n * (kSub + 1));

    // The helices, and the scale that sets the tolerances.
    Box3 swept;
    for (std::size_t i = 0; i < n; ++i) {
        const HelixArc arc =
            detail::helixArc(rates, screw.start.transformPoint(object.positions[i]));
        MovingVertex& m = moving_[i];
        m.x = arc.x;
        m.axial = arc.axial;
        m.W = arc.W;
        m.V = arc.V;
        m.box = detail::helixArcBox(arc, b, 0.0);
        grow(swept, m.box);
    }
    const double scale =
        std::max({obstacles.scale_, boxScale(swept), glm::length(swept.hi - swept.lo)});
    const double margin = kDistanceTolerance * scale;
    detail::inflate(swept, margin);
    if (!overlap(swept, obstacles.triangleNodes_[0].box)) return;
    // The arcs over the sub-intervals [k/8, (k+1)/8] turn by b/8: each lies within the box of
    // its end points and advance, inflated by its sagitta 2 |V| sin^2(b/32) / b.
    const double subQuarter = std::sin(0.25 * b / kSub);
    for (std::size_t i = 0; i < n; ++i) {
        MovingVertex& m = moving_[i];
        detail::inflate(m.box, margin);
        const HelixArc arc{m.x, m.axial, m.W, m.V};
        Vec3* samples = &samples_[i * (kSub + 1)];
        samples[0] = m.x;
        for (int k = 1; k <= kSub; ++k)
            samples[k] = arc.at(b, static_cast<double>(k) / kSub);
        const double sagitta = b > 0.0 ? 2.0 * glm::length(m.V) * subQuarter * subQuarter / b : 0.0;
        m.subInflation = sagitta * (1.0 + 1e-12) + margin;
    }
    const auto arcOf = [this](std::size_t i) {
        const MovingVertex& m = moving_[i];
        return HelixArc{m.x, m.axial, m.W, m.V};
    };
    const std::span<const ObstacleSet::Node> triangleNodes = obstacles.triangleNodes_;
    const std::span<const ObstacleSet::Node> vertexNodes = obstacles.vertexNodes_;
    const std::span<const ObstacleSet::Node> edgeNodes = obstacles.edgeNodes_;

    // Vertex-face: the moving vertex's helix against the obstacle triangle's plane.
    for (std::size_t i = 0; i < n; ++i) {
        const HelixArc arc = arcOf(i);
        const std::int32_t self[1] = {static_cast<std::int32_t>(i)};
        detail::forEachOverlap(triangleNodes, moving_[i].box, [&](int k) {
            const ObstacleSet::Triangle& tri = obstacles.triangles_[static_cast<std::size_t>(k)];
            Box3 triBox;
            grow(triBox, tri.v0);
            grow(triBox, tri.v1);
            grow(triBox, tri.v2);
            double t0 = 0.0, t1 = 0.0;
            if (!maskHull(subintervalMask(self, triBox), kSub, sink.tMax, t0, t1)) return true;
            const Vec3& nrm = tri.normal;
            HelixPlaneFunction f;
            f.f0 = glm::dot(nrm, arc.x) - tri.offset;
            f.B = glm::dot(nrm, arc.axial);
            f.alpha = glm::dot(nrm, arc.W);
            f.beta = glm::dot(nrm, arc.V);
            f.b = b;
            f.scale = std::abs(glm::dot(nrm, arc.x)) + std::abs(tri.offset);
            detail::forEachHelixPlaneRoot(f, t0, t1, [&](double t) {
                const Vec3 x = arc.at(b, t);
                if (!detail::pointInTriangle(x, tri.v0, tri.v1, tri.v2)) return true;
                const double curvature =
                    -b * (f.alpha * std::cos(b * t) + f.beta * std::sin(b * t));
                const double side = sideBefore(f.derivative(t), curvature);
                Contact c;
                c.t = t;
                c.kind = ContactKind::VertexFace;
                c.obstacle = tri.obstacle;
                c.feature = {static_cast<int>(i), tri.index};
                c.point = x;
                c.normal = (side < 0.0 ? -1.0 : 1.0) * nrm;
                return sink.offer(c);
            });
            return true;
        });
    }

    // Face-vertex: in the moving object's frame (frozen at t = 0), the obstacle vertex moves
    // on the inverse screw.
    for (std::size_t j = 0; j < object.triangles.size(); ++j) {
        const auto& tri = object.triangles[j];
        const auto i0 = static_cast<std::size_t>(tri[0]), i1 = static_cast<std::size_t>(tri[1]),
                   i2 = static_cast<std::size_t>(tri[2]);
        Box3 box = moving_[i0].box;
        grow(box, moving_[i1].box);
        grow(box, moving_[i2].box);
        const Vec3 &p0 = moving_[i0].x, &p1 = moving_[i1].x, &p2 = moving_[i2].x;
        const Vec3 N = glm::cross(p1 - p0, p2 - p0);
        const double length = glm::length(N);
        if (!(length > 0.0)) continue;
        const Vec3 nrm = N / length;
        const double offset = glm::dot(nrm, p0);
        detail::forEachOverlap(vertexNodes, box, [&](int k) {
            const ObstacleSet::Vertex& vertex = obstacles.vertices_[static_cast<std::size_t>(k)];
            Box3 point;
            grow(point, vertex.x);
            double t0 = 0.0, t1 = 0.0;
            if (!maskHull(subintervalMask(tri, point), kSub, sink.tMax, t0, t1)) return true;
            const HelixArc arc = detail::helixArc(rates, vertex.x).inverse();
            HelixPlaneFunction f;
            f.f0 = glm::dot(nrm, arc.x) - offset;
            f.B = glm::dot(nrm, arc.axial);
            f.alpha = glm::dot(nrm, arc.W);
            f.beta = glm::dot(nrm, arc.V);
            f.b = b;
            f.scale = std::abs(glm::dot(nrm, arc.x)) + std::abs(offset);
            detail::forEachHelixPlaneRoot(f, t0, t1, [&](double t) {
                if (!detail::pointInTriangle(arc.at(b, t), p0, p1, p2)) return true;
                const double curvature =
                    -b * (f.alpha * std::cos(b * t) + f.beta * std::sin(b * t));
                const double side = sideBefore(f.derivative(t), curvature);
                Contact c;
                c.t = t;
                c.kind = ContactKind::FaceVertex;
                c.obstacle = vertex.obstacle;
                c.feature = {static_cast<int>(j), vertex.index};
                c.point = vertex.x;
                // The obstacle is on the side its vertex came from; the object on the other.
                c.normal = (side > 0.0 ? -1.0 : 1.0) * screw.displacement(t).transformVector(nrm);
                return sink.offer(c);
            });
            return true;
        });
    }

    // Edge-edge: coplanar at a root of g, then the two segments must meet. The roots are
    // sought only over the runs of sub-intervals where the edge's sweep meets the other's box.
    const auto edges = objectEdges(object);
    const double distanceTolerance = kDistanceTolerance * scale;
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const auto ia = static_cast<std::size_t>(edges[e][0]);
        const auto ib = static_cast<std::size_t>(edges[e][1]);
        Box3 box = moving_[ia].box;
        grow(box, moving_[ib].box);
        const HelixArc a0 = arcOf(ia), a1 = arcOf(ib);
        detail::forEachOverlap(edgeNodes, box, [&](int k) {
            const ObstacleSet::Edge& edge = obstacles.edges_[static_cast<std::size_t>(k)];
            Box3 edgeBox;
            grow(edgeBox, edge.p);
            grow(edgeBox, edge.q);
            const unsigned mask = subintervalMask(edges[e], edgeBox);
            if (mask == 0) return true;
            const detail::EdgeEdgeFunction g = detail::edgeEdgeFunction(a0, a1, b, edge.p, edge.q);
            const auto onRoot = [&](double t) {
                const Vec3 A0 = a0.at(b, t), A1 = a1.at(b, t);
                const Vec3 cross = glm::cross(A1 - A0, g.s);
                const double crossLength = glm::length(cross);
                if (!(crossLength > kParallelSine * glm::length(A1 - A0) * glm::length(g.s)))
                    return true;
                Vec3 point;
                if (!detail::segmentsMeet(A0, A1, edge.p, edge.q, distanceTolerance, point))
                    return true;
                double slope = 0.0;
                g.value(t, slope);
                double side = sideBefore(slope, 0.0);
                if (side == 0.0) {
                    // A tangency: the side g keeps just before it.
                    side = sign(g(std::max(0.0, t - 1e-6)));
                }
                Contact c;
                c.t = t;
                c.kind = ContactKind::EdgeEdge;
                c.obstacle = edge.obstacle;
                c.feature = {static_cast<int>(e), edge.index};
                c.point = point;
                c.normal = (side < 0.0 ? -1.0 : 1.0) * (cross / crossLength);
                return sink.offer(c);
            };
            for (int first = 0; first < kSub;) {
                if (!(mask & (1u << first))) {
                    ++first;
                    continue;
                }
                int last = first;
                while (last + 1 < kSub && (mask & (1u << (last + 1))))
                    ++last;
                const double t0 = static_cast<double>(first) / kSub;
                const double t1 = std::min(sink.tMax, static_cast<double>(last + 1) / kSub);
                if (t0 > t1) break;
                if (!detail::forEachEdgeEdgeRoot(g, t0, t1, onRoot)) break;
                first = last + 1;
            }
            return true;
        });
    }
}

// [SECTION] Overlap

bool ContactSolver::overlapsAt(const Pose& pose, const TriMesh& object,
                               const ObstacleSet& obstacles, Contact* contact) {
    if (obstacles.triangleNodes_.empty()) return false;
    const std::size_t n = object.positions.size();
    moving_.resize(n);
    Box3 all;
    for (std::size_t i = 0; i < n; ++i) {
        moving_[i].x = pose.transformPoint(object.positions[i]);
        grow(all, moving_[i].x);
    }
    const double scale = std::max({obstacles.scale_, boxScale(all), glm::length(all.hi - all.lo)});
    const double tol = kDistanceTolerance * scale;
    const std::span<const ObstacleSet::Node> nodes = obstacles.triangleNodes_;
    for (std::size_t j = 0; j < object.triangles.size(); ++j) {
        const auto& tri = object.triangles[j];
        const Vec3 m[3] = {moving_[static_cast<std::size_t>(tri[0])].x,
                           moving_[static_cast<std::size_t>(tri[1])].x,
                           moving_[static_cast<std::size_t>(tri[2])].x};
        Box3 box;
        for (const Vec3& p : m)
            grow(box, p);
        detail::inflate(box, tol);
        bool found = false;
        detail::forEachOverlap(nodes, box, [&](int k) {
            const ObstacleSet::Triangle& o = obstacles.triangles_[static_cast<std::size_t>(k)];
            const Vec3 s[3] = {o.v0, o.v1, o.v2};
            Vec3 point;
            for (int i = 0; i < 3 && !found; ++i) {
                const int a = i, b = (i + 1) % 3;
                if (detail::segmentMeetsTriangle(m[a], m[b], o.v0, o.v1, o.v2, tol, point)) {
                    // A moving edge through an obstacle face: named by its end nearer the face.
                    const double da = std::abs(glm::dot(o.normal, m[a] - o.v0));
                    const double db = std::abs(glm::dot(o.normal, m[b] - o.v0));
                    if (contact) {
                        contact->kind = ContactKind::VertexFace;
                        contact->obstacle = o.obstacle;
                        contact->feature = {tri[static_cast<std::size_t>(da <= db ? a : b)],
                                            o.index};
                        contact->point = point;
                        contact->normal = o.normal;
                    }
                    found = true;
                } else if (detail::segmentMeetsTriangle(s[a], s[b], m[0], m[1], m[2], tol, point)) {
                    // An obstacle edge through a moving face.
                    const Vec3 N = glm::cross(m[1] - m[0], m[2] - m[0]);
                    const Vec3 nrm = N / glm::length(N);
                    const double da = std::abs(glm::dot(nrm, s[a] - m[0]));
                    const double db = std::abs(glm::dot(nrm, s[b] - m[0]));
                    if (contact) {
                        const auto& otri =
                            obstacles.obstacles_[static_cast<std::size_t>(o.obstacle)]
                                .triangles[static_cast<std::size_t>(o.index)];
                        contact->kind = ContactKind::FaceVertex;
                        contact->obstacle = o.obstacle;
                        contact->feature = {static_cast<int>(j),
                                            otri[static_cast<std::size_t>(da <= db ? a : b)]};
                        contact->point = point;
                        contact->normal = -nrm;
                    }
                    found = true;
                }
            }
            return !found;
        });
        if (found) {
            if (contact) contact->t = contact->u = 0.0, contact->segment = 0;
            return true;
        }
    }
    return false;
}

// [SECTION] Queries

std::optional<Contact> ContactSolver::firstContact(const Screw& screw, const TriMesh& object,
                                                   const ObstacleSet& obstacles) {
    Contact start;
    const bool startsTouching = overlapsAt(screw.start, object, obstacles, &start);
    Sink sink;
    sink.tMax = startsTouching ? 0.0 : 1.0;
    scanScrew(screw, object, obstacles, sink);
    if (sink.first) {
        sink.first->u = sink.first->t;
        sink.first->segment = 0;
        return sink.first;
    }
    if (startsTouching) return start;
    return std::nullopt;
}

std::optional<Contact> ContactSolver::firstContact(const Polyscrew& path, const TriMesh& object,
                                                   const ObstacleSet& obstacles) {
    if (path.interpolation() != Interpolation::Screw) return std::nullopt;
    const int m = path.segmentCount();
    if (m == 0) {
        Contact start;
        if (path.keyPoseCount() > 0 && overlapsAt(path.evaluate(0.0), object, obstacles, &start))
            return start;
        return std::nullopt;
    }
    for (int k = 0; k < m; ++k) {
        std::optional<Contact> c =
            k == 0 ? firstContact(path.screw(0), object, obstacles) : std::optional<Contact>{};
        if (k > 0) {
            Sink sink;
            scanScrew(path.screw(k), object, obstacles, sink);
            c = sink.first;
        }
        if (c) {
            c->segment = k;
            c->u = (k + c->t) / m;
            return c;
        }
    }
    return std::nullopt;
}

std::vector<Contact> ContactSolver::allContacts(const Polyscrew& path, const TriMesh& object,
                                                const ObstacleSet& obstacles) {
    std::vector<Contact> starts;
    if (path.interpolation() != Interpolation::Screw) return starts;
    const int m = path.segmentCount();
    Contact start;
    const bool startsTouching =
        path.keyPoseCount() > 0 && overlapsAt(path.evaluate(0.0), object, obstacles, &start);
    if (startsTouching) starts.push_back(start);
    if (m == 0) return starts;
    events_.clear();
    for (int k = 0; k < m; ++k) {
        const std::size_t before = events_.size();
        Sink sink;
        sink.all = true;
        sink.events = &events_;
        scanScrew(path.screw(k), object, obstacles, sink);
        for (std::size_t i = before; i < events_.size(); ++i) {
            events_[i].segment = k;
            events_[i].u = (k + events_[i].t) / m;
        }
    }
    std::stable_sort(events_.begin(), events_.end(),
                     [](const Contact& a, const Contact& b) { return a.u < b.u; });
    // Between two consecutive events the surfaces are either apart or touching throughout
    // (they can only begin or stop touching at an event), so an event starts an interval when
    // the pose halfway back to the previous event is apart: far from both, the static test's
    // tolerance cannot blur a graze into its neighbourhood.
    double previous = 0.0;
    for (const Contact& event : events_) {
        const double gap = event.u - previous;
        const double halfway = previous + 0.5 * gap;
        previous = event.u;
        if (event.u == 0.0 && startsTouching) continue;
        if (gap > 0.0 && overlapsAt(path.evaluate(halfway), object, obstacles, nullptr)) continue;
        if (gap == 0.0 && !starts.empty()) continue;
        starts.push_back(event);
    }
    return starts;
}

}  // namespace motionlab
