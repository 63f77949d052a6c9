// stepWorld: one fixed step of the bug world (docs/bugs.md, "The step").
#pragma once

#include <cstdint>
#include <optional>

#include "bugs/world.h"

namespace motionlab {

// Which is updated first from the forces of a step.
enum class UpdateOrder : std::uint8_t {
    // Semi-implicit (symplectic) Euler: v += dt a, then x += dt v with the new v. Stable for the
    // head's spring while dt^2 x gain < 2 x mass. The only order presets use.
    VelocityThenPosition,
    // Explicit Euler: x += dt v with the old v, then v += dt a. Gains energy on every step (a
    // spring's amplitude grows by sqrt(1 + (omega dt)^2)); here to show why the order matters.
    PositionThenVelocity,
};

// How a step finds each bug's neighbours. Both give bit-identical worlds: the forces are summed
// over neighbours in increasing id, whoever found them.
enum class NeighborSearch : std::uint8_t {
    Grid,        // the uniform grid: O(bugs)
    BruteForce,  // every pair: O(bugs^2), the reference
};

struct StepOptions {
    int threads = 0;  // 0: OpenMP's default (every core). Results never depend on it.
    NeighborSearch neighbors = NeighborSearch::Grid;
    UpdateOrder order = UpdateOrder::VelocityThenPosition;
};

// Advances world by one step of params.dt frames, in this order for every bug, from the state
// at the start of the step (so the order of the bugs does not matter):
//   1. behaviour: the attractor (guide, sumo goal), from the other bugs' start-of-step poses;
//   2. forces: v += dt (gain_R sum R_d + attraction) / mass, omega += dt torque / mass;
//   3. friction, which never reverses a velocity;
//   4. position: x += dt v, heading += dt omega (after 2 and 3: semi-implicit Euler);
//   5. feet: swings advance and land, feet that left their zones lift;
//   6. ring: a centre outside it is out at this step.
// Then the match is updated and world.step increases by 1.
// Bit-identical results for every thread count and run. Costs O(bugs x (neighbours + legs));
// allocates nothing once world.scratch has grown to the world's size.
// Returns an error and leaves the world unchanged when params fail validate(params) or do not
// fit the world (legs per bug). The world's own values must pass validate(world, params); a
// valid world and valid parameters never produce a NaN or an infinity.
std::optional<FieldError> stepWorld(BugWorld& world, const BugParams& params,
                                    const StepOptions& options = {});

}  // namespace motionlab
