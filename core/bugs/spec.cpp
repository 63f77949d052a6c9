// [SECTION] Names
// [SECTION] Checks shared with validate(world)
// [SECTION] validate
#include "bugs/spec.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "bugs/spec_checks.h"
#include "text/enum_names.h"
#include "text/format.h"

namespace motionlab {

// [SECTION] Names

namespace {

using text::EnumName;
using text::nameOf;
using text::valueOf;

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
constexpr std::array<EnumName<SteeringMode>, 2> kSteeringNames{{
    {SteeringMode::Guided, "guided"},
    {SteeringMode::Spring, "spring"},
}};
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
std::string_view steeringModeName(SteeringMode mode) {
    return nameOf(kSteeringNames, mode);
}
std::optional<SteeringMode> steeringModeFromName(std::string_view name) {
    return valueOf(kSteeringNames, name);
}

// [SECTION] Checks shared with validate(world)

namespace bug_checks {

namespace {

// "expected a number from lo to hi, found v", as the preset reader says it.
FieldError rangeError(std::string field, double v, ValueRange range) {
    return FieldError{std::move(field), "expected a number from " + text::formatNumber(range.lo) +
                                            " to " + text::formatNumber(range.hi) + ", found " +
                                            text::formatNumber(v)};
}

// The field's path is built only for an error: validate(params) runs before every step, which
// must not allocate.
template <class Path>
std::optional<FieldError> checkNumberAt(const Path& path, double v, ValueRange range) {
    if (range.contains(v)) return std::nullopt;
    return rangeError(path(), v, range);
}

std::optional<FieldError> checkNumber(const char* field, double v, ValueRange range) {
    return checkNumberAt([field] { return std::string(field); }, v, range);
}

std::optional<FieldError> checkNumber(const std::string& field, double v, ValueRange range) {
    return checkNumberAt([&field] { return field; }, v, range);
}

std::optional<FieldError> checkPoint(const std::string& field, Vec2 p) {
    if (auto e = checkNumberAt([&] { return text::elementPath(field, 0); }, p.x,
                               bug_limits::kCoordinate))
        return e;
    return checkNumberAt([&] { return text::elementPath(field, 1); }, p.y, bug_limits::kCoordinate);
}

template <class Enum, std::size_t N>
std::optional<FieldError> checkEnum(const std::string& field, Enum value,
                                    const std::array<EnumName<Enum>, N>& names, const char* what) {
    if (!nameOf(names, value).empty()) return std::nullopt;
    std::string list;
    for (const auto& entry : names)
        list += (list.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
    return FieldError{field, std::string("unknown ") + what + " (value " +
                                 std::to_string(static_cast<int>(value)) + "); expected one of " +
                                 list};
}

std::optional<FieldError> checkPath(const BugPath& path, const std::string& field) {
    const std::string keyPoses = field + ".keyposes";
    if (path.keyPoses.size() < 2)
        return FieldError{keyPoses, "expected at least 2 key poses [x, y, heading], found " +
                                        std::to_string(path.keyPoses.size())};
    for (std::size_t j = 0; j < path.keyPoses.size(); ++j) {
        const std::string pose = text::elementPath(keyPoses, j);
        if (auto e = checkPoint(pose, path.keyPoses[j].position)) return e;
        if (auto e = checkNumber(text::elementPath(pose, 2), path.keyPoses[j].heading,
                                 bug_limits::kHeading))
            return e;
    }
    return checkNumber(field + ".speed", path.speed, bug_limits::kPathSpeed);
}

std::optional<FieldError> checkBug(const BugSpec& bug, const std::string& path,
                                   const BugParams& params) {
    if (auto e = checkEnum(path + ".behavior", bug.behavior, kBehaviorNames, "behaviour")) return e;
    if (auto e = checkMass(path + ".mass", bug.mass, params)) return e;
    if (auto e = checkPoint(path + ".position", bug.position)) return e;
    if (auto e = checkNumber(path + ".heading", bug.heading, bug_limits::kHeading)) return e;
    if (auto e = checkSteering(path + ".steering", bug.steering)) return e;
    if (bug.target && !bug.waypoints.empty())
        return FieldError{path, "has both a target and waypoints; expected one of them"};
    if (bug.path && bug.target)
        return FieldError{path, "has both a path and a target; expected one of them"};
    if (bug.path && !bug.waypoints.empty())
        return FieldError{path, "has both a path and waypoints; expected one of them"};
    if (bug.target) {
        if (auto e = checkPoint(path + ".target", *bug.target)) return e;
    }
    for (std::size_t j = 0; j < bug.waypoints.size(); ++j)
        if (auto e = checkPoint(text::elementPath(path + ".waypoints", j), bug.waypoints[j]))
            return e;
    if (bug.path) return checkPath(*bug.path, path + ".path");
    return std::nullopt;
}

std::optional<FieldError> checkRecording(const BugRecording& recording,
                                         const std::vector<BugSpec>& bugs) {
    const std::size_t n = bugs.size();
    if (recording.bug >= n)
        return FieldError{"recording.bug",
                          n == 0 ? "expected the id of a bug, but the world has none; found " +
                                       std::to_string(recording.bug)
                                 : "expected the id of one of the " + std::to_string(n) +
                                       " bugs, 0 to " + std::to_string(n - 1) + ", found " +
                                       std::to_string(recording.bug)};
    const BugSpec& bug = bugs[recording.bug];
    if (bug.behavior != Behavior::Controlled)
        return FieldError{"recording.bug", "expected a controlled bug; bug " +
                                               std::to_string(recording.bug) + " is \"" +
                                               std::string(behaviorName(bug.behavior)) + "\""};
    if (bug.path)
        return FieldError{"recording.bug",
                          "expected a bug without a path; bug " + std::to_string(recording.bug) +
                              " follows one, and the path and the recording would both set its "
                              "target"};
    if (recording.targets.size() > bug_limits::kMaxRecordingSteps)
        return FieldError{"recording.targets",
                          "expected at most " + std::to_string(bug_limits::kMaxRecordingSteps) +
                              " steps, found " + std::to_string(recording.targets.size())};
    for (std::size_t k = 0; k < recording.targets.size(); ++k)
        if (recording.targets[k]) {
            if (auto e =
                    checkPoint(text::elementPath("recording.targets", k), *recording.targets[k]))
                return e;
        }
    return std::nullopt;
}

}  // namespace

std::optional<FieldError> checkRing(const Ring& ring) {
    if (auto e = checkPoint("world.ring.centre", ring.center)) return e;
    return checkNumber("world.ring.radius", ring.radius, bug_limits::kRingRadius);
}

std::optional<FieldError> checkTrees(const std::vector<Tree>& trees) {
    if (trees.size() > bug_limits::kMaxTrees)
        return FieldError{"world.trees", "expected at most " +
                                             std::to_string(bug_limits::kMaxTrees) +
                                             " trees, found " + std::to_string(trees.size())};
    for (std::size_t i = 0; i < trees.size(); ++i) {
        const std::string path = text::elementPath("world.trees", i);
        if (auto e = checkPoint(path + ".position", trees[i].position)) return e;
        if (auto e = checkNumber(path + ".radius", trees[i].radius, bug_limits::kTreeRadius))
            return e;
    }
    return std::nullopt;
}

std::optional<FieldError> checkBugCount(std::size_t count) {
    if (count <= bug_limits::kMaxBugs) return std::nullopt;
    char memory[32];
    std::snprintf(memory, sizeof memory, "%.1f GB",
                  static_cast<double>(bug_limits::kMaxBugs * bug_limits::kBugBytes) * 1e-9);
    return FieldError{"bugs", "expected at most " + std::to_string(bug_limits::kMaxBugs) +
                                  " bugs (the limit of one world, about " + memory + "), found " +
                                  std::to_string(count)};
}

std::optional<FieldError> checkMass(const std::string& field, double mass,
                                    const BugParams& params) {
    if (auto e = checkNumber(field, mass, bug_limits::kMass)) return e;
    // Semi-implicit Euler keeps the head's spring stable while (omega dt)^2 < 4, and the head's
    // sideways mode has omega^2 = 2 gain / mass (docs/bugs.md, "Integration").
    const double dt2gain = params.dt * params.dt * params.physics.attractionGain;
    if (dt2gain < 2.0 * mass) return std::nullopt;
    return FieldError{field,
                      "too light for a stable head spring: dt^2 x attraction_gain must be "
                      "below 2 x mass, so with dt " +
                          text::formatNumber(params.dt) + " and attraction_gain " +
                          text::formatNumber(params.physics.attractionGain) +
                          " the mass must be above " + text::formatNumber(dt2gain / 2.0) +
                          "; found " + text::formatNumber(mass)};
}

std::optional<FieldError> checkBehavior(const std::string& field, Behavior behavior) {
    return checkEnum(field, behavior, kBehaviorNames, "behaviour");
}

std::optional<FieldError> checkSteering(const std::string& field, SteeringMode mode) {
    return checkEnum(field, mode, kSteeringNames, "steering mode");
}

}  // namespace bug_checks

// [SECTION] validate

using namespace bug_checks;

std::optional<FieldError> validate(const BugPhysics& physics) {
    for (const auto& field : kPhysicsFields)
        if (auto e = checkNumberAt([&] { return text::childPath("physics", field.name); },
                                   physics.*field.member, field.range))
            return e;
    return std::nullopt;
}

std::optional<FieldError> validate(const GaitParams& gait) {
    if (gait.legs < bug_limits::kMinLegs || gait.legs > bug_limits::kMaxLegs)
        return FieldError{"gait.legs", "expected an integer from " +
                                           std::to_string(bug_limits::kMinLegs) + " to " +
                                           std::to_string(bug_limits::kMaxLegs) + ", found " +
                                           std::to_string(gait.legs)};
    for (const auto& field : kGaitFields)
        if (auto e = checkNumberAt([&] { return text::childPath("gait", field.name); },
                                   gait.*field.member, field.range))
            return e;
    if (nameOf(kMappingNames, gait.mapping).empty())
        return checkEnum("gait.mapping", gait.mapping, kMappingNames, "swing mapping");
    if (nameOf(kCoordinationNames, gait.coordination).empty())
        return checkEnum("gait.coordination", gait.coordination, kCoordinationNames,
                         "leg coordination");
    return std::nullopt;
}

std::optional<FieldError> validate(const BugParams& params) {
    if (auto e = validate(params.physics)) return e;
    if (auto e = validate(params.gait)) return e;
    return checkNumber("dt", params.dt, bug_limits::kDt);
}

std::optional<FieldError> validate(const BugWorldSpec& spec) {
    const BugParams params = spec.params();
    if (spec.ring) {
        if (auto e = checkRing(*spec.ring)) return e;
    }
    if (auto e = checkTrees(spec.trees)) return e;
    if (auto e = validate(params)) return e;
    if (auto e = checkBugCount(spec.bugs.size())) return e;
    std::size_t waypoints = 0, pathKeyPoses = 0;
    for (std::size_t i = 0; i < spec.bugs.size(); ++i) {
        if (auto e = checkBug(spec.bugs[i], text::elementPath("bugs", i), params)) return e;
        waypoints += spec.bugs[i].waypoints.size();
        if (waypoints > bug_limits::kMaxWaypoints)
            return FieldError{text::elementPath("bugs", i) + ".waypoints",
                              "expected at most " + std::to_string(bug_limits::kMaxWaypoints) +
                                  " waypoints in the whole world"};
        if (spec.bugs[i].path) pathKeyPoses += spec.bugs[i].path->keyPoses.size();
        if (pathKeyPoses > bug_limits::kMaxPathKeyPoses)
            return FieldError{text::elementPath("bugs", i) + ".path.keyposes",
                              "expected at most " + std::to_string(bug_limits::kMaxPathKeyPoses) +
                                  " path key poses in the whole world"};
    }
    if (spec.recording) {
        if (auto e = checkRecording(*spec.recording, spec.bugs)) return e;
    }
    if (spec.seed > static_cast<std::uint64_t>(bug_limits::kMaxSeed))
        return FieldError{"seed", "expected an integer from 0 to " +
                                      std::to_string(bug_limits::kMaxSeed) + ", found " +
                                      std::to_string(spec.seed)};
    return std::nullopt;
}

}  // namespace motionlab
