// Feet and gait: toe-down feet stay fixed on the floor; a foot that leaves its reachable zone
// swings to the far side of the zone in its hip's frame (docs/bugs.md, "Feet").
#pragma once

#include <array>
#include <span>

#include "bugs/world.h"

namespace motionlab {

// Where each leg's hip and rest point are, for one gait. Hip i is in the body frame at
// hipRadius (cos t_i, sin t_i), t_i = 2 pi (i + 1/2) / legs; its rest point g_i is in the hip's
// frame (origin at the hip's point on the floor, axes of the body) at
// (restRadius - hipRadius) (cos t_i, sin t_i), so restRadius from the centre.
struct LegLayout {
    int legs = 0;
    std::array<double, bug_limits::kMaxLegs> hipX{}, hipY{};    // body frame
    std::array<double, bug_limits::kMaxLegs> restX{}, restY{};  // hip frame
};
LegLayout legLayout(const GaitParams& gait);

// The mapped phase sigma(s) of a swing at phase s in [0, 1]: sigma(0) = 0, sigma(1) = 1.
double mapSwingPhase(SwingMapping mapping, double s);

// How long a swing over horizontal distance lasts, in frames: distance / swingSpeed, but no
// longer than the ballistic hop that peaks at stepHeight, sqrt(8 stepHeight / gravity).
double swingDuration(const GaitParams& gait, double distance);
// The longest swing of a gait: sqrt(8 stepHeight / gravity) frames.
double longestSwing(const GaitParams& gait);

// The height of a swing of duration frames at mapped phase sigma: the ballistic arc
// gravity tau (duration - tau) / 2 at tau = sigma x duration, peaking at gravity duration^2 / 8.
double swingHeight(const GaitParams& gait, double duration, double sigma);

// Updates one bug's feet after its body has moved to body (heading (cosA, sinA)): advances the
// swings and lands the finished ones exactly on their targets, then lifts toe-down feet that
// have left their zones as gait.coordination allows. feet and swings are the bug's own
// (layout.legs of each). May change body.nextTripodGroup.
void updateFeet(BugBody& body, double cosA, double sinA, std::span<Foot> feet,
                std::span<Swing> swings, const LegLayout& layout, const GaitParams& gait,
                double dt);

// A foot's world position from a point (u, v) of its hip's frame, for a body at (x, y) with
// heading (cosA, sinA).
inline Vec2 hipToWorld(double x, double y, double cosA, double sinA, double hipX, double hipY,
                       double u, double v) {
    const double bx = hipX + u, by = hipY + v;  // body frame
    return Vec2(x + cosA * bx - sinA * by, y + sinA * bx + cosA * by);
}

// The inverse: a world point in the hip's frame.
inline Vec2 worldToHip(double x, double y, double cosA, double sinA, double hipX, double hipY,
                       double wx, double wy) {
    const double dx = wx - x, dy = wy - y;
    return Vec2(cosA * dx + sinA * dy - hipX, -sinA * dx + cosA * dy - hipY);
}

}  // namespace motionlab
