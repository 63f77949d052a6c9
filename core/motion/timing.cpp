#include "motion/timing.h"

#include <algorithm>
#include <cmath>

#include "motion/analysis.h"

namespace motionlab {

namespace {

// The Fritsch-Butland tangent at a knot between a segment of length h0 and secant s0 and one of
// length h1 and secant s1 (both secants positive).
double harmonicTangent(double h0, double s0, double h1, double s1) {
    const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
    return (w0 + w1) / (w0 / s0 + w1 / s1);
}

}  // namespace

void TimingMap::assign(std::span<const double> times, int keyPoseCount, bool closed,
                       double duration) {
    keyPoses_ = std::max(keyPoseCount, 0);
    duration_ = duration > 0.0 ? duration : 1.0;
    const int n = keyPoses_;
    const int m = n < 2 ? 0 : (closed ? n : n - 1);  // segments, as Motion::keyPoseParameter
    timed_ = m > 0 && times.size() == static_cast<std::size_t>(n);
    knots_ = m + 1;
    const int knots = knots_;
    times_.resize(static_cast<std::size_t>(std::max(knots, n)));
    parameters_.resize(times_.size());
    slopes_.resize(times_.size());
    for (int j = 0; j < knots; ++j)
        parameters_[static_cast<std::size_t>(j)] = m == 0 ? 0.0 : static_cast<double>(j) / m;
    if (m > 0) parameters_[static_cast<std::size_t>(m)] = 1.0;
    if (!timed_) {
        for (int j = 0; j < knots; ++j)
            times_[static_cast<std::size_t>(j)] =
                parameters_[static_cast<std::size_t>(j)] * duration_;
        if (m > 0) times_[static_cast<std::size_t>(m)] = duration_;
        for (double& slope : slopes_)
            slope = 1.0 / duration_;
        end_ = duration_;
        return;
    }
    for (int j = 0; j < n; ++j)
        times_[static_cast<std::size_t>(j)] = times[static_cast<std::size_t>(j)];
    if (closed)
        times_[static_cast<std::size_t>(n)] =
            times_[static_cast<std::size_t>(n - 1)] +
            (times_[static_cast<std::size_t>(n - 1)] - times_[0]) / (n - 1);
    end_ = times_[static_cast<std::size_t>(m)];

    const auto h = [&](int k) {
        return times_[static_cast<std::size_t>(k + 1)] - times_[static_cast<std::size_t>(k)];
    };
    const auto secant = [&](int k) {
        return (parameters_[static_cast<std::size_t>(k + 1)] -
                parameters_[static_cast<std::size_t>(k)]) /
               h(k);
    };
    for (int k = 1; k < m; ++k)
        slopes_[static_cast<std::size_t>(k)] =
            harmonicTangent(h(k - 1), secant(k - 1), h(k), secant(k));
    if (closed) {
        const double wrap = harmonicTangent(h(m - 1), secant(m - 1), h(0), secant(0));
        slopes_[0] = wrap;
        slopes_[static_cast<std::size_t>(m)] = wrap;
    } else {
        slopes_[0] = secant(0);
        slopes_[static_cast<std::size_t>(m)] = secant(m - 1);
    }
}

void TimingMap::assign(const MotionSpec& spec, double duration) {
    const auto& keys = spec.keyPoses;
    scratch_.clear();
    if (!keys.empty() && keys.front().time) {
        scratch_.reserve(keys.size());
        for (const KeyPose& key : keys)
            scratch_.push_back(key.time.value_or(0.0));
    }
    assign(scratch_, static_cast<int>(keys.size()), spec.closed, duration);
}

int TimingMap::segmentAt(double t) const {
    const auto begin = times_.begin();
    const int k = static_cast<int>(std::upper_bound(begin, begin + knots_, t) - begin) - 1;
    return std::clamp(k, 0, std::max(knots_ - 2, 0));
}

double TimingMap::parameter(double t) const {
    if (!timed_) return std::clamp(t / duration_, 0.0, 1.0);
    if (!(t > times_[0])) return 0.0;
    if (t >= end_) return 1.0;
    const int k = segmentAt(t);
    const std::size_t i = static_cast<std::size_t>(k);
    const double t0 = times_[i], hk = times_[i + 1] - t0;
    const double u0 = parameters_[i], delta = (parameters_[i + 1] - u0) / hk;
    const double d0 = slopes_[i], d1 = slopes_[i + 1];
    const double s = (t - t0) / hk;
    const double c2 = 3.0 * delta - 2.0 * d0 - d1, c3 = d0 + d1 - 2.0 * delta;
    return std::clamp(u0 + hk * s * (d0 + s * (c2 + s * c3)), u0, parameters_[i + 1]);
}

double TimingMap::rate(double t) const {
    if (!timed_) return t < 0.0 || t > duration_ ? 0.0 : 1.0 / duration_;
    if (t < times_[0] || t > end_) return 0.0;
    const int k = segmentAt(t);
    const std::size_t i = static_cast<std::size_t>(k);
    const double t0 = times_[i], hk = times_[i + 1] - t0;
    const double delta = (parameters_[i + 1] - parameters_[i]) / hk;
    const double d0 = slopes_[i], d1 = slopes_[i + 1];
    const double s = (t - t0) / hk;
    const double c2 = 3.0 * delta - 2.0 * d0 - d1, c3 = d0 + d1 - 2.0 * delta;
    return d0 + s * (2.0 * c2 + 3.0 * s * c3);
}

double TimingMap::time(double u) const {
    u = std::clamp(u, 0.0, 1.0);
    if (!timed_) return u * duration_;
    if (u <= 0.0) return times_[0];
    if (u >= 1.0) return end_;
    double lo = times_[0], hi = end_;
    for (int step = 0; step < 200 && lo < hi; ++step) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        if (parameter(mid) < u) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return hi;
}

void timedSpeedProfile(const Polyscrew& path, const TimingMap& timing, bool perSecond,
                       std::span<double> linear, std::span<double> angular) {
    const std::size_t n = std::min(linear.size(), angular.size());
    const double end = timing.endTime();
    for (std::size_t i = 0; i < n; ++i) {
        const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
        // Without times u = f exactly (t / duration of t = f x duration may round).
        const double t = f * end;
        const double u = timing.timed() ? timing.parameter(t) : f;
        int segment = 0;
        double local = 0.0;
        path.locate(u, segment, local);
        const MotionDerivatives d = segmentDerivatives(path, segment, local);
        const double scale = perSecond ? timing.rate(t) : 1.0;
        linear[i] = glm::length(d.velocity) * scale;
        angular[i] = glm::length(d.angularVelocity) * scale;
    }
}

}  // namespace motionlab
