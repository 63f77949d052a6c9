// The planar case of a screw: a twist is a rotation about a fixed centre, or a translation.
// A polytwist joins consecutive planar key poses with twists (the lecture's 2D polyscrew).
#pragma once

#include <span>
#include <vector>

#include "math/types.h"

namespace motionlab {

// A planar pose: position O and heading angle (radians) of the frame I = (cos, sin).
struct Pose2 {
    Vec2 O{0.0, 0.0};
    double heading = 0.0;

    Vec2 transformPoint(const Vec2& local) const;
};

// The planar rigid motion from start to end by the shorter rotation (angle in (-pi, pi]).
// Evaluation goes through the SE(2) twist, continuous through angle = 0.
struct Twist {
    Pose2 start;
    double angle = 0.0;     // relative rotation in (-pi, pi]
    Vec2 v{0.0, 0.0};       // translational part of the twist (world coordinates)
    Vec2 center{0.0, 0.0};  // the fixed point when angle != 0; start.O for a pure translation

    bool isTranslation() const { return angle == 0.0; }
    // The pose at t (any real t).
    Pose2 evaluate(double t) const;
    // Where the world point p (attached to the object at t = 0) is at t: an arc about center.
    Vec2 movePoint(const Vec2& p, double t) const;
};

Twist makeTwist(const Pose2& start, const Pose2& end);

// Key poses joined by twists, parameterised like Polyscrew: segment k covers [k/m, (k+1)/m];
// open motions clamp u to [0, 1], closed ones wrap it.
class Polytwist {
  public:
    Polytwist() = default;
    Polytwist(std::span<const Pose2> keyPoses, bool closed);

    int segmentCount() const { return static_cast<int>(twists_.size()); }
    const Twist& twist(int k) const { return twists_[static_cast<std::size_t>(k)]; }
    std::span<const Pose2> keyPoses() const { return keyPoses_; }
    bool closed() const { return closed_; }
    Pose2 evaluate(double u) const;

  private:
    std::vector<Pose2> keyPoses_;
    std::vector<Twist> twists_;
    bool closed_ = false;
};

}  // namespace motionlab
