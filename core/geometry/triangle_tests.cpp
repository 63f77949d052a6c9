// Static tests between points, segments and triangles (contact_detail.h), inclusive, with
// tolerances: the contact solver's inside tests and its overlap test at the start of a motion.
#include <algorithm>
#include <cmath>

#include "geometry/contact_detail.h"

namespace motionlab::detail {

namespace {

// Barycentric coordinates may fall this far below 0 (a relative distance outside an edge).
constexpr double kBarycentricTolerance = 1e-10;

}  // namespace

bool pointInTriangle(const Vec3& x, const Vec3& v0, const Vec3& v1, const Vec3& v2) {
    const Vec3 N = glm::cross(v1 - v0, v2 - v0);
    const double nn = glm::dot(N, N);
    if (!(nn > 0.0)) return false;
    const double limit = -kBarycentricTolerance * nn;
    return glm::dot(glm::cross(v1 - v0, x - v0), N) >= limit &&
           glm::dot(glm::cross(v2 - v1, x - v1), N) >= limit &&
           glm::dot(glm::cross(v0 - v2, x - v2), N) >= limit;
}

bool segmentsMeet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double tol,
                  Vec3& point) {
    // The closest points of the two closed segments (Ericson, Real-Time Collision Detection,
    // 5.1.9), then their distance.
    const Vec3 d1 = b - a, d2 = d - c, r = a - c;
    const double A = glm::dot(d1, d1), E = glm::dot(d2, d2), F = glm::dot(d2, r);
    double s = 0.0, t = 0.0;
    if (A <= 0.0 && E <= 0.0) {
        s = t = 0.0;
    } else if (A <= 0.0) {
        t = std::clamp(F / E, 0.0, 1.0);
    } else {
        const double C = glm::dot(d1, r);
        if (E <= 0.0) {
            s = std::clamp(-C / A, 0.0, 1.0);
        } else {
            const double B = glm::dot(d1, d2);
            const double denom = A * E - B * B;
            s = denom > 0.0 ? std::clamp((B * F - C * E) / denom, 0.0, 1.0) : 0.0;
            t = (B * s + F) / E;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-C / A, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((B - C) / A, 0.0, 1.0);
            }
        }
    }
    const Vec3 p1 = a + s * d1, p2 = c + t * d2;
    point = 0.5 * (p1 + p2);
    return glm::length(p1 - p2) <= tol;
}

bool segmentMeetsTriangle(const Vec3& a, const Vec3& b, const Vec3& v0, const Vec3& v1,
                          const Vec3& v2, double tol, Vec3& point) {
    const Vec3 N = glm::cross(v1 - v0, v2 - v0);
    const double length = glm::length(N);
    if (!(length > 0.0)) return false;
    const Vec3 n = N / length;
    const double da = glm::dot(n, a - v0), db = glm::dot(n, b - v0);
    if (std::abs(da) <= tol && std::abs(db) <= tol) {
        // In the plane: an end inside, or a crossing of an edge.
        if (pointInTriangle(a, v0, v1, v2)) return point = a, true;
        if (pointInTriangle(b, v0, v1, v2)) return point = b, true;
        return segmentsMeet(a, b, v0, v1, tol, point) || segmentsMeet(a, b, v1, v2, tol, point) ||
               segmentsMeet(a, b, v2, v0, tol, point);
    }
    if ((da > tol && db > tol) || (da < -tol && db < -tol)) return false;
    double lambda = 0.0;
    if (std::abs(da) <= tol) {
        lambda = 0.0;
    } else if (std::abs(db) <= tol) {
        lambda = 1.0;
    } else {
        lambda = da / (da - db);
    }
    const Vec3 x = a + lambda * (b - a);
    if (!pointInTriangle(x - glm::dot(n, x - v0) * n, v0, v1, v2)) return false;
    point = x;
    return true;
}

void deriveEdges(std::span<const std::array<std::int32_t, 3>> triangles,
                 std::vector<std::array<std::int32_t, 2>>& edges) {
    edges.clear();
    for (const auto& tri : triangles) {
        for (int i = 0; i < 3; ++i) {
            const std::int32_t a = tri[static_cast<std::size_t>(i)];
            const std::int32_t b = tri[static_cast<std::size_t>((i + 1) % 3)];
            edges.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
}

}  // namespace motionlab::detail
