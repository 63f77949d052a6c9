#include "motion/analysis.h"

#include <algorithm>
#include <cmath>

namespace motionlab {

MotionDerivatives segmentDerivatives(const Polyscrew& path, int segment, double t) {
    MotionDerivatives d;
    if (segment < 0 || segment >= path.segmentCount()) return d;
    const double m = static_cast<double>(path.segmentCount());
    const Screw& screw = path.screw(segment);
    // Both kinds turn about the fixed world axis of the relative rotation at a constant rate.
    d.angularVelocity = m * screw.omega;
    if (path.interpolation() == Interpolation::Decoupled) {
        const int n = path.keyPoseCount();
        const Pose& a = path.keyPoses()[static_cast<std::size_t>(segment)];
        const Pose& b = path.keyPoses()[static_cast<std::size_t>((segment + 1) % n)];
        d.velocity = m * (b.O - a.O);
        return d;
    }
    // d/dt exp(t xi) p = omega x p(t) + v, the spatial twist applied to the moving point.
    const Vec3 origin = screw.evaluate(t).O;
    const Vec3 dOdt = glm::cross(screw.omega, origin) + screw.v;
    d.velocity = m * dOdt;
    d.acceleration = m * m * glm::cross(screw.omega, dOdt);
    return d;
}

MotionAnalysis analyzeMotion(const Polyscrew& path) {
    MotionAnalysis a;
    const int m = path.segmentCount();
    a.segments = m;
    if (m == 0) return a;
    const double mm = static_cast<double>(m);
    for (int k = 0; k < m; ++k) {
        const MotionDerivatives start = segmentDerivatives(path, k, 0.0);
        // A helix is run at constant speed, a line too: length = speed over the segment.
        a.pathLength += glm::length(start.velocity) / mm;
        a.totalRotation += path.screw(k).angle;
        const MotionDerivatives end = segmentDerivatives(path, k, 1.0);
        a.maxSpeed = std::max({a.maxSpeed, glm::length(start.velocity), glm::length(end.velocity)});
        a.maxAngularSpeed = std::max(a.maxAngularSpeed, glm::length(start.angularVelocity));
    }
    // Junctions: pose i joins segment i - 1 (ending) and segment i (starting).
    const int first = path.closed() ? 0 : 1;
    for (int i = first; i < m; ++i) {
        const int before = (i - 1 + m) % m;
        const MotionDerivatives left = segmentDerivatives(path, before, 1.0);
        const MotionDerivatives right = segmentDerivatives(path, i, 0.0);
        const double u = static_cast<double>(i) / mm;
        const auto track = [u](double jump, double& best, double& where) {
            if (jump > best) {
                best = jump;
                where = u;
            }
        };
        track(glm::length(right.velocity - left.velocity), a.maxLinearVelocityJump,
              a.maxLinearVelocityJumpU);
        track(glm::length(right.angularVelocity - left.angularVelocity), a.maxAngularVelocityJump,
              a.maxAngularVelocityJumpU);
        track(glm::length(right.acceleration - left.acceleration), a.maxLinearAccelerationJump,
              a.maxLinearAccelerationJumpU);
    }
    return a;
}

void speedProfile(const Polyscrew& path, std::span<double> linear, std::span<double> angular) {
    const std::size_t n = std::min(linear.size(), angular.size());
    for (std::size_t i = 0; i < n; ++i) {
        const double u = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
        int segment = 0;
        double t = 0.0;
        path.locate(u, segment, t);
        const MotionDerivatives d = segmentDerivatives(path, segment, t);
        linear[i] = glm::length(d.velocity);
        angular[i] = glm::length(d.angularVelocity);
    }
}

}  // namespace motionlab
