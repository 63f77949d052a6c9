// Seeded random bug worlds, for scale tests and benchmarks (docs/bugs.md, "Random worlds"), and the
// one mapping from random bits to doubles that the bug world uses.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bugs/spec.h"

namespace motionlab {

// base with its bugs replaced by count random ones: centres uniform in a square of area
// 20 x count around the ring's centre (or the origin), random headings, 40 % controlled (with a
// target in the square), 20 % aggressive, 20 % submissive, 10 % sumo, 10 % idle, and no
// recording (base's drove one of the bugs that are replaced). Uses
// std::mt19937_64(seed) with its own mapping to doubles, so the world is the same on every
// platform.
BugWorldSpec randomWorldSpec(const BugWorldSpec& base, std::size_t count, std::uint64_t seed);

// [0, 1) from one 64-bit draw: the top 53 bits, scaled. The only mapping from random bits to
// doubles in the bug world (std distributions differ between standard libraries).
inline double unitInterval(std::uint64_t bits) {
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace motionlab
