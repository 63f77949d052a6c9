// stateHash: FNV-1a (64-bit) over the bits of a bug world's state, field by field (never the
// raw bytes of a struct, whose padding is not state). Fields added after version 1 are hashed
// only when they differ from their default, so that the hashes of older worlds stay what they
// were.
#include <bit>
#include <cstdint>

#include "bugs/world.h"

namespace motionlab {

namespace {

class Fnv1a {
  public:
    // The 8 bytes of v, least significant first.
    void add(std::uint64_t v) {
        for (int byte = 0; byte < 8; ++byte) {
            hash_ ^= (v >> (8 * byte)) & 0xFF;
            hash_ *= 0x100000001B3ULL;
        }
    }
    void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
    void add(std::int64_t v) { add(static_cast<std::uint64_t>(v)); }
    void add(std::uint32_t v) { add(std::uint64_t{v}); }
    void add(bool v) { add(std::uint64_t{v ? 1u : 0u}); }
    void addByte(std::uint8_t v) { add(std::uint64_t{v}); }
    std::uint64_t value() const { return hash_; }

  private:
    std::uint64_t hash_ = 0xCBF29CE484222325ULL;
};

}  // namespace

std::uint64_t stateHash(const BugWorld& world) {
    Fnv1a h;
    h.add(world.step);
    h.addByte(static_cast<std::uint8_t>(world.match.winner));
    h.add(world.match.endStep);
    h.add(static_cast<std::uint64_t>(world.bodies.size()));
    h.add(static_cast<std::int64_t>(world.legsPerBug));
    for (const BugBody& b : world.bodies) {
        for (const double v : {b.x, b.y, b.heading, b.vx, b.vy, b.omega, b.mass})
            h.add(v);
        h.addByte(static_cast<std::uint8_t>(b.behavior));
        h.addByte(b.nextTripodGroup);
    }
    for (const BugSteering& s : world.steering) {
        for (const double v : {s.guideX, s.guideY, s.targetX, s.targetY})
            h.add(v);
        h.add(s.waypointBegin);
        h.add(s.waypointCount);
        h.add(s.waypointIndex);
        h.add(s.hasTarget);
        // Added after version 1: hashed only when it is not the default, so that the hashes of
        // older worlds (every bug guided) stay what they were.
        if (s.mode != SteeringMode::Guided) h.addByte(static_cast<std::uint8_t>(s.mode));
    }
    for (const std::int64_t out : world.outStep)
        h.add(out);
    for (const Foot& f : world.feet) {
        for (const double v : {f.x, f.y, f.z})
            h.add(v);
        h.addByte(static_cast<std::uint8_t>(f.state));
    }
    for (const Swing& s : world.swings)
        for (const double v : {s.startX, s.startY, s.targetX, s.targetY, s.duration, s.elapsed})
            h.add(v);
    return h.value();
}

}  // namespace motionlab
