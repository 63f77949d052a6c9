#include "polyscrew.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace motionlab {

Polyscrew::Polyscrew(std::span<const Pose> keyPoses, bool closed, Interpolation interpolation) {
    assign(keyPoses, closed, interpolation);
}

void Polyscrew::assign(std::span<const Pose> keyPoses, bool closed, Interpolation interpolation) {
    keyPoses_.assign(keyPoses.begin(), keyPoses.end());
    closed_ = closed;
    interpolation_ = interpolation;
    const int n = keyPoseCount();
    segmentCount_ = n < 2 ? 0 : (closed ? n : n - 1);

    screws_.clear();
    decoupled_.clear();
    screws_.reserve(static_cast<std::size_t>(segmentCount_));
    for (int k = 0; k < segmentCount_; ++k) {
        const Pose& a = keyPoses_[static_cast<std::size_t>(k)];
        const Pose& b = keyPoses_[static_cast<std::size_t>((k + 1) % n)];
        // At a half-turn, follow the previous screw's axis so the axes do not flip.
        if (k > 0) {
            screws_.push_back(makeScrew(a, b, screws_.back().axisDirection));
        } else {
            screws_.push_back(makeScrew(a, b));
        }
    }
    if (interpolation == Interpolation::Decoupled) {
        decoupled_.reserve(static_cast<std::size_t>(segmentCount_));
        for (int k = 0; k < segmentCount_; ++k) {
            decoupled_.push_back(
                makeDecoupledSegment(keyPoses_[static_cast<std::size_t>(k)],
                                     keyPoses_[static_cast<std::size_t>((k + 1) % n)]));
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
    // The end of a segment is its next key pose, exactly (t == 0 is exact by construction).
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
