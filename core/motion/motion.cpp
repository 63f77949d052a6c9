#include "motion/motion.h"

#include <algorithm>

namespace motionlab {

bool Motion::update(const MotionSpec& spec) {
    converted_.resize(spec.keyPoses.size());
    for (std::size_t i = 0; i < spec.keyPoses.size(); ++i)
        converted_[i] = spec.keyPoses[i].toPose();
    return update(converted_, spec.closed, spec.interpolation, spec.subdivision);
}

bool Motion::update(std::span<const Pose> keyPoses, bool closed, Interpolation interpolation,
                    const SubdivisionSettings& settings) {
    const bool same = built_ && closed == closed_ && interpolation == interpolation_ &&
                      settings == settings_ && keyPoses.size() == keyPoses_.size() &&
                      std::equal(keyPoses.begin(), keyPoses.end(), keyPoses_.begin());
    if (same) return false;
    keyPoses_.assign(keyPoses.begin(), keyPoses.end());
    closed_ = closed;
    interpolation_ = interpolation;
    settings_ = settings;
    subdivide(keyPoses_, closed, settings, interpolation, refined_, workspace_);
    path_.assign(refined_, closed, interpolation);
    built_ = true;
    return true;
}

double Motion::keyPoseParameter(int j) const {
    const int n = static_cast<int>(keyPoses_.size());
    const int m = n < 2 ? 0 : (closed_ ? n : n - 1);
    return m == 0 ? 0.0 : static_cast<double>(j) / m;
}

}  // namespace motionlab
