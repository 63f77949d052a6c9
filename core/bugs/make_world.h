// Building the runtime world (bugs/world.h) from its editable form (bugs/spec.h): bodies at rest,
// guides at the heads, feet on the floor, bugs outside the ring out. Above the gait and the ring,
// whose rules it applies to the new world.
#pragma once

#include <cstdint>

#include "bugs/spec.h"
#include "bugs/world.h"

namespace motionlab {

// The world of a valid spec (validate(spec)) at step 0: bodies at rest, guides at the heads,
// every foot toe-down at a random point of its zone (from spec.seed), bugs outside the ring out
// at step 0. O(bugs x legs + waypoints).
BugWorld makeWorld(const BugWorldSpec& spec);

// Places every foot toe-down at a random point of its zone (from seed), for gait.legs legs per
// bug. makeWorld does this; call it after changing the number of legs.
void placeFeet(BugWorld& world, const GaitParams& gait, std::uint64_t seed);

}  // namespace motionlab
