// randomWorldSpec: seeded random bug worlds for scale tests and benchmarks.
#include "bugs/random_world.h"

#include <cmath>
#include <random>

namespace motionlab {

namespace {

// Mean floor area per bug: about four other centres within the default repulsion radius 5.
constexpr double kAreaPerBug = 20.0;

}  // namespace

BugWorldSpec randomWorldSpec(const BugWorldSpec& base, std::size_t count, std::uint64_t seed) {
    BugWorldSpec spec = base;
    spec.bugs.clear();
    spec.recording.reset();  // it drove one of the bugs that are gone
    spec.bugs.reserve(count);
    std::mt19937_64 engine(seed);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * unitInterval(engine());
    };
    const Vec2 center = base.ring ? base.ring->center : Vec2(0.0, 0.0);
    const double half = 0.5 * std::sqrt(kAreaPerBug * static_cast<double>(count));
    for (std::size_t i = 0; i < count; ++i) {
        BugSpec bug;
        bug.position = Vec2(uniform(center.x - half, center.x + half),
                            uniform(center.y - half, center.y + half));
        bug.heading = uniform(-kPi, kPi);
        const double kind = unitInterval(engine());
        if (kind < 0.4) {
            bug.behavior = Behavior::Controlled;
            bug.target = Vec2(uniform(center.x - half, center.x + half),
                              uniform(center.y - half, center.y + half));
        } else if (kind < 0.6) {
            bug.behavior = Behavior::Aggressive;
        } else if (kind < 0.8) {
            bug.behavior = Behavior::Submissive;
        } else if (kind < 0.9) {
            bug.behavior = Behavior::Sumo;
            bug.mass = kDefaultSumoMass;
        } else {
            bug.behavior = Behavior::Idle;
        }
        spec.bugs.push_back(bug);
    }
    return spec;
}

}  // namespace motionlab
