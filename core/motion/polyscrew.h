// Polyscrews: one screw between each pair of consecutive key poses (Powell & Rossignac).
#pragma once

#include <span>
#include <vector>

#include "math/pose.h"
#include "motion/decoupled.h"
#include "motion/screw.h"
#include "motion/spec.h"

namespace motionlab {

// A motion through key poses V_0 .. V_{n-1}, one segment per consecutive pair, plus
// V_{n-1} -> V_0 when closed. With m segments (n - 1 open, n closed), segment k covers the global
// parameter range [k/m, (k+1)/m] and reaches V_k at u = k/m.
//
// The segments (screws, or lerp + slerp for Interpolation::Decoupled) are built once by assign();
// evaluate() reuses them and allocates nothing. With fewer than two key poses there are no
// segments: evaluate() returns the only key pose, or the identity when there is none.
class Polyscrew {
  public:
    Polyscrew() = default;
    Polyscrew(std::span<const Pose> keyPoses, bool closed,
              Interpolation interpolation = Interpolation::Screw);

    // Replaces the key poses and rebuilds every segment. The key poses must be valid poses.
    void assign(std::span<const Pose> keyPoses, bool closed,
                Interpolation interpolation = Interpolation::Screw);

    int keyPoseCount() const { return static_cast<int>(keyPoses_.size()); }
    int segmentCount() const { return segmentCount_; }
    bool closed() const { return closed_; }
    Interpolation interpolation() const { return interpolation_; }
    const std::vector<Pose>& keyPoses() const { return keyPoses_; }
    // Screw k joins key pose k to key pose (k + 1) mod n. Built for both interpolation modes,
    // so the screw axes can be shown for a decoupled motion too.
    const Screw& screw(int k) const { return screws_[static_cast<std::size_t>(k)]; }
    std::span<const Screw> screws() const { return screws_; }

    // Segment index and local parameter t in [0, 1] for global u. Open motions clamp u to
    // [0, 1]; closed motions wrap it, so u = 1.25 is u = 0.25. A u within a few ulps of k/m
    // gives t == 0 on segment k (or t == 1 on the last segment of an open motion).
    void locate(double u, int& segment, double& t) const;
    // The pose at global parameter u. At u = k/m (to within rounding of the division) it is
    // key pose k, bit for bit.
    Pose evaluate(double u) const;
    // The pose at local parameter t (any real t, extrapolating) of segment k.
    Pose evaluateSegment(int segment, double t) const;

  private:
    std::vector<Pose> keyPoses_;
    std::vector<Screw> screws_;
    std::vector<DecoupledSegment> decoupled_;
    int segmentCount_ = 0;
    bool closed_ = false;
    Interpolation interpolation_ = Interpolation::Screw;
};

// The runtime poses of a motion spec's key poses (normalising their quaternions).
std::vector<Pose> toPoses(std::span<const KeyPose> keyPoses);

}  // namespace motionlab
