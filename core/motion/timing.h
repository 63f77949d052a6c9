// The timing of a motion: the map from time (seconds) to the motion parameter u in [0, 1] that
// playback and export sample. Key pose j sits at u_j = j/m (m segments, as
// Motion::keyPoseParameter); its time is the key pose's `time` when the spec has times, or
// u_j x duration when it has none. Between the keys the map is a monotone cubic Hermite curve
// (Fritsch-Carlson tangents), so it is strictly increasing and C1: the speed per second stays
// continuous across the keys as smoothing intends.
// [SECTION] Rules
// [SECTION] TimingMap
// [SECTION] Speeds over time
#pragma once

#include <span>
#include <vector>

#include "motion/polyscrew.h"
#include "motion/spec.h"

namespace motionlab {

// [SECTION] Rules
//
// - No times: the map is u = t / duration for t in [0, duration], exactly (the editor's even
//   spacing), and endTime() is the duration.
// - Times (every key pose has one, validate() checks it): knots (t_j, u_j) for every key pose;
//   an open motion ends at the last key's time, a closed loop (whose closing segment returns to
//   key 0 at u = 1) ends one mean key spacing after the last key:
//   t_end = t_{n-1} + (t_{n-1} - t_0) / (n - 1), so that evenly spaced times starting at 0 give
//   the map of no times. Before the first key's time the motion holds at u = 0; after the end,
//   at u = 1.
// - Tangents (du/dt at the knots): the weighted harmonic mean of the neighbouring secants
//   (Fritsch-Butland, the form of Fritsch-Carlson that MATLAB's pchip uses) at inner knots; the
//   one-sided secant at the ends of an open motion; for a closed loop the first and last knot
//   share the harmonic mean of the last and first secants, so a loop that starts at t = 0 is C1
//   across its wrap. Each tangent is at most three times either secant: the cubic is monotone.

// [SECTION] TimingMap

class TimingMap {
  public:
    // Builds the map of keyPoseCount key poses, open or closed; times holds one time per key
    // pose (strictly increasing, as validate() requires) or is empty for even spacing over
    // duration (> 0). Fewer than 2 key poses give the map of no times. Allocates only when the
    // number of key poses grows.
    void assign(std::span<const double> times, int keyPoseCount, bool closed, double duration);
    // The spec's key poses and their times (when the first has one), over duration when they
    // have none.
    void assign(const MotionSpec& spec, double duration);

    // Whether the key poses have times (otherwise the map is u = t / duration).
    bool timed() const { return timed_; }
    // The time at which u = 1.
    double endTime() const { return end_; }
    // Key pose j's time (u_j x duration without times), 0 <= j < key poses.
    double keyTime(int j) const { return times_[static_cast<std::size_t>(j)]; }
    int keyPoseCount() const { return keyPoses_; }

    // u at time t, clamped to [0, 1] outside [first key's time, endTime()]. Exact at every
    // knot. Allocates nothing; a binary search over the knots and a cubic.
    double parameter(double t) const;
    // du/dt at time t (per second): at a knot, the one tangent both segments share; 0 outside
    // the timed range.
    double rate(double t) const;
    // The inverse: the time at which the motion reaches u (u clamped to [0, 1]), by bisection
    // on the monotone cubic (to the last bit, about 60 steps). Allocates nothing.
    double time(double u) const;

  private:
    // The segment k with times_[k] <= t < times_[k + 1], clamped to the first and last.
    int segmentAt(double t) const;

    bool timed_ = false;
    int keyPoses_ = 0;
    int knots_ = 1;  // key poses, plus the end of a closed loop
    double duration_ = 1.0;
    double end_ = 1.0;
    // Knots: every key pose, then for a closed loop the end (end_, 1).
    std::vector<double> times_, parameters_, slopes_;
    std::vector<double> scratch_;  // assign(spec) gathers the times here
};

// [SECTION] Speeds over time

// The speed profile over time, for plots: sample i at t_i = i / (size - 1) x endTime (one sample:
// t = 0), at u = timing.parameter(t_i): linear[i] = |dO/du| and angular[i] = |angular velocity|
// per u, or per second when perSecond (multiplied by du/dt). Without times and per u this is
// speedProfile() (motion/analysis.h) exactly. No allocation.
void timedSpeedProfile(const Polyscrew& path, const TimingMap& timing, bool perSecond,
                       std::span<double> linear, std::span<double> angular);

}  // namespace motionlab
