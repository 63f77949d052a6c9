// [SECTION] Names
// [SECTION] Validation
// [SECTION] Building a world
#include "bugs/world.h"

#include <array>
#include <charconv>
#include <cmath>
#include <random>

#include "bugs/gait.h"
#include "bugs/ring.h"
#include "bugs/sin_cos.h"

namespace motionlab {

// [SECTION] Names

namespace {

template <class Enum>
struct EnumName {
    Enum value;
    std::string_view name;
};

constexpr std::array<EnumName<Behavior>, 5> kBehaviorNames{{
    {Behavior::Idle, "idle"},
    {Behavior::Controlled, "controlled"},
    {Behavior::Aggressive, "aggressive"},
    {Behavior::Submissive, "submissive"},
    {Behavior::Sumo, "sumo"},
}};
constexpr std::array<EnumName<SwingMapping>, 3> kMappingNames{{
    {SwingMapping::Linear, "linear"},
    {SwingMapping::Smoothstep, "smoothstep"},
    {SwingMapping::Sine, "sine"},
}};
constexpr std::array<EnumName<LegCoordination>, 3> kCoordinationNames{{
    {LegCoordination::Independent, "independent"},
    {LegCoordination::NoNeighborLift, "no-neighbour-lift"},
    {LegCoordination::Tripod, "tripod"},
}};
constexpr std::array<EnumName<MatchWinner>, 4> kWinnerNames{{
    {MatchWinner::None, "none"},
    {MatchWinner::User, "user"},
    {MatchWinner::Sumo, "sumo"},
    {MatchWinner::Draw, "draw"},
}};

template <class Enum, std::size_t N>
std::string_view nameOf(const std::array<EnumName<Enum>, N>& names, Enum value) {
    for (const auto& entry : names)
        if (entry.value == value) return entry.name;
    return {};
}

template <class Enum, std::size_t N>
std::optional<Enum> valueOf(const std::array<EnumName<Enum>, N>& names, std::string_view name) {
    for (const auto& entry : names)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

}  // namespace

std::string_view behaviorName(Behavior behavior) {
    return nameOf(kBehaviorNames, behavior);
}
std::optional<Behavior> behaviorFromName(std::string_view name) {
    return valueOf(kBehaviorNames, name);
}
std::string_view swingMappingName(SwingMapping mapping) {
    return nameOf(kMappingNames, mapping);
}
std::optional<SwingMapping> swingMappingFromName(std::string_view name) {
    return valueOf(kMappingNames, name);
}
std::string_view legCoordinationName(LegCoordination coordination) {
    return nameOf(kCoordinationNames, coordination);
}
std::optional<LegCoordination> legCoordinationFromName(std::string_view name) {
    return valueOf(kCoordinationNames, name);
}
std::string_view matchWinnerName(MatchWinner winner) {
    return nameOf(kWinnerNames, winner);
}

// [SECTION] Validation

namespace {

std::string number(double v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string indexed(std::string_view path, std::size_t i) {
    return std::string(path) + "[" + std::to_string(i) + "]";
}

std::string child(std::string_view path, std::string_view name) {
    return path.empty() ? std::string(name) : std::string(path) + "." + std::string(name);
}

// "expected a number from lo to hi, found v", as the preset reader says it.
BugError rangeError(std::string field, double v, ValueRange range) {
    return BugError{std::move(field), "expected a number from " + number(range.lo) + " to " +
                                          number(range.hi) + ", found " + number(v)};
}

// The field's path is built only for an error: validate(params) runs before every step, which
// must not allocate.
template <class Path>
std::optional<BugError> checkNumberAt(const Path& path, double v, ValueRange range) {
    if (range.contains(v)) return std::nullopt;
    return rangeError(path(), v, range);
}

std::optional<BugError> checkNumber(const char* field, double v, ValueRange range) {
    return checkNumberAt([field] { return std::string(field); }, v, range);
}

std::optional<BugError> checkNumber(const std::string& field, double v, ValueRange range) {
    return checkNumberAt([&field] { return field; }, v, range);
}

std::optional<BugError> checkPoint(const std::string& field, Vec2 p) {
    if (auto e = checkNumberAt([&] { return indexed(field, 0); }, p.x, bug_limits::kCoordinate))
        return e;
    return checkNumberAt([&] { return indexed(field, 1); }, p.y, bug_limits::kCoordinate);
}

template <class Enum, std::size_t N>
std::optional<BugError> checkEnum(const std::string& field, Enum value,
                                  const std::array<EnumName<Enum>, N>& names, const char* what) {
    if (!nameOf(names, value).empty()) return std::nullopt;
    std::string list;
    for (const auto& entry : names)
        list += (list.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
    return BugError{field, std::string("unknown ") + what + " (value " +
                               std::to_string(static_cast<int>(value)) + "); expected one of " +
                               list};
}

std::optional<BugError> checkMass(const std::string& field, double mass, const BugParams& params) {
    if (auto e = checkNumber(field, mass, bug_limits::kMass)) return e;
    // Semi-implicit Euler keeps the head's spring stable while (omega dt)^2 < 4, and the head's
    // sideways mode has omega^2 = 2 gain / mass (docs/bugs.md, "Integration").
    const double dt2gain = params.dt * params.dt * params.physics.attractionGain;
    if (dt2gain < 2.0 * mass) return std::nullopt;
    return BugError{field,
                    "too light for a stable head spring: dt^2 x attraction_gain must be "
                    "below 2 x mass, so with dt " +
                        number(params.dt) + " and attraction_gain " +
                        number(params.physics.attractionGain) + " the mass must be above " +
                        number(dt2gain / 2.0) + "; found " + number(mass)};
}

std::optional<BugError> checkRing(const Ring& ring) {
    if (auto e = checkPoint("world.ring.centre", ring.center)) return e;
    return checkNumber("world.ring.radius", ring.radius, bug_limits::kRingRadius);
}

std::optional<BugError> checkTrees(const std::vector<Tree>& trees) {
    if (trees.size() > bug_limits::kMaxTrees)
        return BugError{"world.trees", "expected at most " + std::to_string(bug_limits::kMaxTrees) +
                                           " trees, found " + std::to_string(trees.size())};
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const std::string path = indexed("world.trees", i);
        if (auto e = checkPoint(path + ".position", trees[i].position)) return e;
        if (auto e = checkNumber(path + ".radius", trees[i].radius, bug_limits::kTreeRadius))
            return e;
    }
    return std::nullopt;
}

std::optional<BugError> checkBugCount(std::size_t count) {
    if (count <= bug_limits::kMaxBugs) return std::nullopt;
    return BugError{"bugs", "expected at most " + std::to_string(bug_limits::kMaxBugs) +
                                " bugs, found " + std::to_string(count)};
}

std::optional<BugError> checkBug(const BugSpec& bug, const std::string& path,
                                 const BugParams& params) {
    if (auto e = checkEnum(path + ".behavior", bug.behavior, kBehaviorNames, "behaviour")) return e;
    if (auto e = checkMass(path + ".mass", bug.mass, params)) return e;
    if (auto e = checkPoint(path + ".position", bug.position)) return e;
    if (auto e = checkNumber(path + ".heading", bug.heading, bug_limits::kHeading)) return e;
    if (bug.target && !bug.waypoints.empty())
        return BugError{path, "has both a target and waypoints; expected one of them"};
    if (bug.target) {
        if (auto e = checkPoint(path + ".target", *bug.target)) return e;
    }
    for (std::size_t j = 0; j < bug.waypoints.size(); ++j)
        if (auto e = checkPoint(indexed(path + ".waypoints", j), bug.waypoints[j])) return e;
    return std::nullopt;
}

}  // namespace

std::optional<BugError> validate(const BugPhysics& physics) {
    for (const auto& field : kPhysicsFields)
        if (auto e = checkNumberAt([&] { return child("physics", field.name); },
                                   physics.*field.member, field.range))
            return e;
    return std::nullopt;
}

std::optional<BugError> validate(const GaitParams& gait) {
    if (gait.legs < bug_limits::kMinLegs || gait.legs > bug_limits::kMaxLegs)
        return BugError{"gait.legs", "expected an integer from " +
                                         std::to_string(bug_limits::kMinLegs) + " to " +
                                         std::to_string(bug_limits::kMaxLegs) + ", found " +
                                         std::to_string(gait.legs)};
    for (const auto& field : kGaitFields)
        if (auto e = checkNumberAt([&] { return child("gait", field.name); }, gait.*field.member,
                                   field.range))
            return e;
    if (nameOf(kMappingNames, gait.mapping).empty())
        return checkEnum("gait.mapping", gait.mapping, kMappingNames, "swing mapping");
    if (nameOf(kCoordinationNames, gait.coordination).empty())
        return checkEnum("gait.coordination", gait.coordination, kCoordinationNames,
                         "leg coordination");
    return std::nullopt;
}

std::optional<BugError> validate(const BugParams& params) {
    if (auto e = validate(params.physics)) return e;
    if (auto e = validate(params.gait)) return e;
    return checkNumber("dt", params.dt, bug_limits::kDt);
}

std::optional<BugError> validate(const BugWorldSpec& spec) {
    const BugParams params = spec.params();
    if (spec.ring) {
        if (auto e = checkRing(*spec.ring)) return e;
    }
    if (auto e = checkTrees(spec.trees)) return e;
    if (auto e = validate(params)) return e;
    if (auto e = checkBugCount(spec.bugs.size())) return e;
    std::size_t waypoints = 0;
    for (std::size_t i = 0; i < spec.bugs.size(); ++i) {
        if (auto e = checkBug(spec.bugs[i], indexed("bugs", i), params)) return e;
        waypoints += spec.bugs[i].waypoints.size();
        if (waypoints > bug_limits::kMaxWaypoints)
            return BugError{indexed("bugs", i) + ".waypoints",
                            "expected at most " + std::to_string(bug_limits::kMaxWaypoints) +
                                " waypoints in the whole world"};
    }
    if (spec.seed > static_cast<std::uint64_t>(bug_limits::kMaxSeed))
        return BugError{"seed", "expected an integer from 0 to " +
                                    std::to_string(bug_limits::kMaxSeed) + ", found " +
                                    std::to_string(spec.seed)};
    return std::nullopt;
}

std::optional<BugError> validateShape(const BugWorld& world, const BugParams& params) {
    const std::size_t n = world.bodies.size();
    if (world.steering.size() != n || world.outStep.size() != n)
        return BugError{"bugs", "the steering and out-step arrays must have one entry per bug"};
    if (world.legsPerBug != params.gait.legs)
        return BugError{"gait.legs", "the world's bugs have " + std::to_string(world.legsPerBug) +
                                         " legs, the parameters " +
                                         std::to_string(params.gait.legs) +
                                         "; call placeFeet after changing the number of legs"};
    const std::size_t feet = n * static_cast<std::size_t>(world.legsPerBug);
    if (world.feet.size() != feet || world.swings.size() != feet)
        return BugError{"gait.legs", "the feet and swing arrays must have legs x bugs entries"};
    return std::nullopt;
}

std::optional<BugError> validate(const BugWorld& world, const BugParams& params) {
    if (auto e = validate(params)) return e;
    if (world.ring) {
        if (auto e = checkRing(*world.ring)) return e;
    }
    if (auto e = checkTrees(world.trees)) return e;
    if (auto e = checkBugCount(world.bodies.size())) return e;
    if (auto e = validateShape(world, params)) return e;
    const std::size_t n = world.bodies.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string path = indexed("bugs", i);
        const BugBody& b = world.bodies[i];
        if (auto e = checkEnum(path + ".behavior", b.behavior, kBehaviorNames, "behaviour"))
            return e;
        if (auto e = checkMass(path + ".mass", b.mass, params)) return e;
        if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.heading) ||
            !std::isfinite(b.vx) || !std::isfinite(b.vy) || !std::isfinite(b.omega))
            return BugError{path, "position, heading and velocities must be finite numbers"};
        const BugSteering& s = world.steering[i];
        if (!std::isfinite(s.guideX) || !std::isfinite(s.guideY) || !std::isfinite(s.targetX) ||
            !std::isfinite(s.targetY))
            return BugError{path + ".target", "guide and target must be finite numbers"};
        if (std::size_t{s.waypointBegin} + s.waypointCount > world.waypoints.size() ||
            (s.waypointCount > 0 && s.waypointIndex >= s.waypointCount))
            return BugError{path + ".waypoints", "the waypoint range is outside the world's list"};
    }
    return std::nullopt;
}

// [SECTION] Building a world

void placeFeet(BugWorld& world, const GaitParams& gait, std::uint64_t seed) {
    const LegLayout layout = legLayout(gait);
    const std::size_t n = world.bodies.size();
    const auto legs = static_cast<std::size_t>(layout.legs);
    world.legsPerBug = layout.legs;
    world.feet.assign(n * legs, Foot{});
    world.swings.assign(n * legs, Swing{});
    // A stream of its own, so that the feet do not repeat the draws that placed random bugs.
    std::mt19937_64 engine(seed ^ 0x9E3779B97F4A7C15ULL);
    for (std::size_t i = 0; i < n; ++i) {
        const BugBody& body = world.bodies[i];
        const SinCos trig = sinCos(body.heading);
        const double c = trig.cos, s = trig.sin;
        for (std::size_t k = 0; k < legs; ++k) {
            // Uniform in the zone's disc.
            const double r = gait.zoneRadius * std::sqrt(unitInterval(engine()));
            const double angle = 2.0 * kPi * unitInterval(engine());
            const SinCos around = sinCos(angle);
            const double u = layout.restX[k] + r * around.cos;
            const double v = layout.restY[k] + r * around.sin;
            const Vec2 p = hipToWorld(body.x, body.y, c, s, layout.hipX[k], layout.hipY[k], u, v);
            Swing& swing = world.swings[i * legs + k];
            swing.startX = swing.targetX = u;
            swing.startY = swing.targetY = v;
            world.feet[i * legs + k] = Foot{p.x, p.y, 0.0, FootState::ToeDown};
        }
    }
}

BugWorld makeWorld(const BugWorldSpec& spec) {
    BugWorld world;
    world.ring = spec.ring;
    world.trees = spec.trees;
    const std::size_t n = spec.bugs.size();
    world.bodies.resize(n);
    world.steering.resize(n);
    world.outStep.assign(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        const BugSpec& bug = spec.bugs[i];
        BugBody& body = world.bodies[i];
        body.x = bug.position.x;
        body.y = bug.position.y;
        body.heading = bug.heading;
        body.mass = bug.mass;
        body.behavior = bug.behavior;
        BugSteering& s = world.steering[i];
        const SinCos trig = sinCos(bug.heading);
        s.guideX = bug.position.x + trig.cos;  // at the head
        s.guideY = bug.position.y + trig.sin;
        s.waypointBegin = static_cast<std::uint32_t>(world.waypoints.size());
        if (bug.target) {
            world.waypoints.push_back(*bug.target);
        } else {
            world.waypoints.insert(world.waypoints.end(), bug.waypoints.begin(),
                                   bug.waypoints.end());
        }
        s.waypointCount = static_cast<std::uint32_t>(world.waypoints.size() - s.waypointBegin);
        if (s.waypointCount > 0) {
            s.hasTarget = true;
            s.targetX = world.waypoints[s.waypointBegin].x;
            s.targetY = world.waypoints[s.waypointBegin].y;
        }
    }
    placeFeet(world, spec.gait, spec.seed);
    markOutOfRing(world);
    updateMatch(world);
    return world;
}

void setTarget(BugWorld& world, std::size_t bug, std::optional<Vec2> target) {
    if (bug >= world.steering.size()) return;
    BugSteering& s = world.steering[bug];
    if (target && !(std::isfinite(target->x) && std::isfinite(target->y))) return;
    s.waypointBegin = 0;
    s.waypointCount = 0;
    s.waypointIndex = 0;
    s.hasTarget = target.has_value();
    if (target) {
        s.targetX = target->x;
        s.targetY = target->y;
    }
}

}  // namespace motionlab
