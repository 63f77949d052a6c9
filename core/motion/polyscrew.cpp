#include "motion/polyscrew.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "math/parallel.h"

namespace motionlab {

namespace {

// Motions with fewer segments build on one thread.
constexpr std::size_t kParallelSegments = 512;

}  // namespace

Polyscrew::Polyscrew(std::span<const Pose> keyPoses, bool closed, Interpolation interpolation) {
    assign(keyPoses, closed, interpolation);
}

void Polyscrew::assign(std::span<const Pose> keyPoses, bool closed, Interpolation interpolation) {
    keyPoses_.assign(keyPoses.begin(), keyPoses.end());
    closed_ = closed;
    interpolation_ = interpolation;
    const int n = keyPoseCount();
    segmentCount_ = n < 2 ? 0 : (closed ? n : n - 1);

    const std::size_t m = static_cast<std::size_t>(segmentCount_);
    const auto next = [n](std::size_t k) { return (k + 1) % static_cast<std::size_t>(n); };
    screws_.resize(m);
    // The screws are independent, so both cores may build them; only a half-turn, whose axis
    // sign is a free choice, then follows the previous screw's axis (in order, so the result
    // is the same on any number of threads).
    parallelFor(m, m >= kParallelSegments ? defaultThreadCount() : 1,
                [&](std::size_t k) { screws_[k] = makeScrew(keyPoses_[k], keyPoses_[next(k)]); });
    for (std::size_t k = 1; k < m; ++k) {
        const Vec3& previousAxis = screws_[k - 1].axisDirection;
        if (screws_[k].angle > kPi - 1e-14 &&
            glm::dot(screws_[k].axisDirection, previousAxis) < 0.0) {
            screws_[k] = makeScrew(keyPoses_[k], keyPoses_[next(k)], previousAxis);
        }
    }
    decoupled_.clear();
    if (interpolation == Interpolation::Decoupled) {
        decoupled_.resize(m);
        for (std::size_t k = 0; k < m; ++k) {
            decoupled_[k] = makeDecoupledSegment(keyPoses_[k], keyPoses_[next(k)]);
        }
    }
}

void Polyscrew::locate(double u, int& segment, double& t) const {
    segment = 0;
    t = 0.0;
    if (segmentCount_ == 0 || std::isnan(u)) return;
    const double m = static_cast<double>(segmentCount_);
    if (closed_) {
        if (!std::isfinite(u)) return;
        u -= std::floor(u);  // in [0, 1]; may round up to exactly 1
    } else {
        u = std::clamp(u, 0.0, 1.0);
    }
    double x = u * m;  // in [0, m]: truncation is floor, without a libm call
    // u = k/m rounds to within an ulp or two of k: land exactly on the key pose.
    const double nearest = static_cast<double>(static_cast<long long>(x + 0.5));
    if (std::abs(x - nearest) <= 4.0 * DBL_EPSILON * nearest) x = nearest;
    const double k = std::min(static_cast<double>(static_cast<long long>(x)), m - 1.0);
    segment = static_cast<int>(k);
    t = x - k;
}

Pose Polyscrew::evaluateSegment(int segment, double t) const {
    const std::size_t k = static_cast<std::size_t>(segment);
    if (interpolation_ == Interpolation::Decoupled) return decoupled_[k].evaluate(t);
    return screws_[k].evaluate(t);
}

Pose Polyscrew::evaluate(double u) const {
    if (segmentCount_ == 0) return keyPoses_.empty() ? Pose::identity() : keyPoses_.front();
    int k = 0;
    double t = 0.0;
    locate(u, k, t);
    // The ends of a segment are its key poses, exactly: a screw is exact at t == 0 by
    // construction, but lerp + slerp goes through the quaternion and back.
    if (t == 0.0) return keyPoses_[static_cast<std::size_t>(k)];
    if (t == 1.0) return keyPoses_[static_cast<std::size_t>((k + 1) % keyPoseCount())];
    return evaluateSegment(k, t);
}

std::vector<Pose> toPoses(std::span<const KeyPose> keyPoses) {
    std::vector<Pose> poses;
    poses.reserve(keyPoses.size());
    for (const KeyPose& k : keyPoses)
        poses.push_back(k.toPose());
    return poses;
}

}  // namespace motionlab
