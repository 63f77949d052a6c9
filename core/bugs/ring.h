// The sumo ring: bugs whose centre leaves it are out, and a match between the user's side and
// the sumo bugs ends when one side has no bug left in it (docs/bugs.md, "Ring and match").
#pragma once

#include "bugs/world.h"

namespace motionlab {

// Whether a centre at (x, y) is outside the ring: strictly farther than its radius.
inline bool outsideRing(const Ring& ring, double x, double y) {
    const double dx = x - ring.center.x, dy = y - ring.center.y;
    return dx * dx + dy * dy > ring.radius * ring.radius;
}

// Marks every bug outside the ring that is not out yet as out at world.step. Nothing without a
// ring. O(bugs).
void markOutOfRing(BugWorld& world);

// Ends the match at world.step if one side has no bug left in the ring: the other side wins,
// or it is a draw when neither has. A match needs a ring and bugs on both sides; one that is
// over stays over. O(bugs) while a match is on, O(1) otherwise.
void updateMatch(BugWorld& world);

}  // namespace motionlab
