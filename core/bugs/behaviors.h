// Behaviours: which point attracts a bug, and the force and torque that the attraction puts on
// its head (docs/bugs.md, "Behaviours" and "Guides"). Used by stepWorld for one bug at a time;
// nothing here touches another bug's data.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "bugs/world.h"

namespace motionlab {

// The nearest of the candidates a search is offered, in any order: the smallest squared
// distance, ties to the lowest id, so the choice does not depend on the order of the offers.
struct NearestBug {
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t id = kNone;
    std::uint32_t slot = 0;  // where the caller keeps the candidate's data
    double distance2 = std::numeric_limits<double>::infinity();

    bool found() const { return id != kNone; }
    void offer(std::uint32_t candidate, std::uint32_t candidateSlot, double candidateDistance2) {
        if (candidateDistance2 < distance2 || (candidateDistance2 == distance2 && candidate < id)) {
            id = candidate;
            slot = candidateSlot;
            distance2 = candidateDistance2;
        }
    }
};

// Whether a bug looks for the nearest other bug at all (aggressive, submissive, sumo).
constexpr bool searchesForNearest(Behavior behavior) {
    return behavior == Behavior::Aggressive || behavior == Behavior::Submissive ||
           behavior == Behavior::Sumo;
}

// A submissive bug follows only a bug whose centre is within this angle of its heading.
inline constexpr double kFollowHalfAngleCos = 0.5;  // cos 60 degrees

// Whether another bug, offset (ox, oy) = its centre - this bug's centre, with heading
// (otherCos, otherSin), may be chosen by a bug of this behaviour with heading (cosA, sinA):
// - a submissive bug falls in line: it follows only a bug in front of it (within 60 degrees of
//   its heading) that heads its way (headings less than 90 degrees apart). Two followers that
//   chose each other would chase each other's tails round in a circle, faster and faster.
// - a sumo bug fights only bugs still in the ring.
// - an aggressive bug goes for any bug.
inline bool mayChoose(Behavior behavior, double ox, double oy, double cosA, double sinA,
                      double otherCos, double otherSin, bool otherIsOut) {
    if (behavior == Behavior::Submissive) {
        // Every test is made and the results and-ed, without a branch: which neighbours pass
        // is as good as random, and searches call this for every bug in the vicinity.
        const double along = ox * cosA + oy * sinA;
        const bool inFront = along > 0.0;
        const bool withinAngle =
            along * along > kFollowHalfAngleCos * kFollowHalfAngleCos * (ox * ox + oy * oy);
        const bool headingMyWay = cosA * otherCos + sinA * otherSin > 0.0;
        return inFront & withinAngle & headingMyWay;
    }
    if (behavior == Behavior::Sumo) return !otherIsOut;
    return true;
}

// An axis-aligned box [x0, x1] x [y0, y1].
struct SearchBox {
    double x0, y0, x1, y1;
};

// A box holding every centre within vicinity of (x, y) that a bug of this behaviour with heading
// (cosA, sinA) may choose (mayChoose): the square around it, or for a submissive bug the box of
// its follow cone, the sector of the vicinity within 60 degrees of its heading (about half the
// square). Both are a little wider than exact, so that rounding never drops a bug.
inline SearchBox searchBox(Behavior behavior, double x, double y, double cosA, double sinA,
                           double vicinity) {
    const double r = vicinity * (1.0 + 0x1.0p-30);
    if (behavior != Behavior::Submissive) return SearchBox{x - r, y - r, x + r, y + r};
    // The sector's box is that of its apex and of the arc between the edge directions, heading
    // -+ 60 degrees; the arc reaches +-r along an axis where it crosses that axis's direction,
    // which is where the heading is within 60 degrees of it (cosine above 1/2). Near the limit
    // the full reach is taken.
    constexpr double kSin60 = 0.86602540378443864676;
    constexpr double kLimit = 0.5 - 0x1.0p-30;
    const double cosLow = 0.5 * cosA + kSin60 * sinA, sinLow = 0.5 * sinA - kSin60 * cosA;
    const double cosHigh = 0.5 * cosA - kSin60 * sinA, sinHigh = 0.5 * sinA + kSin60 * cosA;
    const double left = -cosA > kLimit ? -1.0 : std::min({0.0, cosLow, cosHigh});
    const double right = cosA > kLimit ? 1.0 : std::max({0.0, cosLow, cosHigh});
    const double bottom = -sinA > kLimit ? -1.0 : std::min({0.0, sinLow, sinHigh});
    const double top = sinA > kLimit ? 1.0 : std::max({0.0, sinLow, sinHigh});
    const double margin = r * 0x1.0p-30;
    return SearchBox{x + r * left - margin, y + r * bottom - margin, x + r * right + margin,
                     y + r * top + margin};
}

// The point a searching bug goes for on the bug it chose, given that bug's centre and heading
// and the searching bug's head: the head (aggressive), the centre (sumo), or for a submissive
// bug the tail, or with followGap > 0 the point that far from the tail towards the follower's
// head (no farther than the head itself). followGap 0 is the lecture's rule.
Vec2 goalOnBug(Behavior behavior, double x, double y, double cosA, double sinA, Vec2 seekerHead,
               double followGap);

// What an attractor does to a bug: the force on its head and the torque about its centre.
struct Attraction {
    double fx = 0.0, fy = 0.0;
    double torque = 0.0;
};

// Updates the bug's steering for this step and returns its attraction, from the start-of-step
// body with heading (cosA, sinA):
// - controlled: moves on to the next waypoint once the head is within reach of the target,
//   then walks the guide towards the target at guideSpeed; the spring A_d(guide - head) pulls
//   the head. With steering.mode Spring the guide is the target itself (no walk, no lead), so
//   the spring A_d(target - head) breaks while the target is beyond the attraction radius.
// - aggressive, submissive: the same with goal (the point found on the chosen bug), at
//   chaseSpeed.
// - sumo: a pull of mass x sumoPull towards goal, the chosen bug's centre; none once out.
// - idle, or no goal: no attraction, and the guide waits at the head.
// Force and torque at the head: F, and F . j with j = (-sinA, cosA) the lateral axis.
Attraction steer(const BugBody& body, double cosA, double sinA, bool isOut,
                 std::optional<Vec2> goal, BugSteering& steering, std::span<const Vec2> waypoints,
                 const BugPhysics& physics, double dt);

}  // namespace motionlab
