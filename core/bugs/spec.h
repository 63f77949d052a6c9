// Walking bugs, the editable form (docs/bugs.md): the parameters and their valid ranges, the
// world as a preset holds it (BugWorldSpec), and validate(), which states every rule a spec must
// keep before makeWorld (bugs/make_world.h) builds the runtime world from it.
// [SECTION] Units and valid ranges
// [SECTION] Parameters: physics, gait, the step
// [SECTION] The document form: BugWorldSpec
// [SECTION] Validation
//
// Units: lengths in bug radii (the body is a ball of radius 1), time in frames, the lecture's
// unit of time: its constants are per frame. A step advances the world by dt frames, so dt = 1
// is the lecture's update exactly. The floor is the plane z = 0 with z up; a bug's centre is at
// height 0.5 and its heading a is measured from +x towards +y.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

// [SECTION] Units and valid ranges

// A closed interval [lo, hi] of valid values.
struct ValueRange {
    double lo, hi;
    bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

// Valid ranges of every parameter, shared by validate() and the preset reader, so both give
// the same bounds. Radii, gains and speeds in the units above.
namespace bug_limits {
inline constexpr ValueRange kInteractionRadius{0.01, 1000.0};  // repulsion, attraction
inline constexpr ValueRange kGain{0.0, 100.0};
inline constexpr ValueRange kFriction{0.0, 100.0};
inline constexpr ValueRange kVicinity{0.0, 1000.0};
inline constexpr ValueRange kFollowGap{0.0, 1000.0};
inline constexpr ValueRange kSumoPull{0.0, 100.0};
inline constexpr ValueRange kGuideSpeed{0.001, 1000.0};
inline constexpr ValueRange kGuideLead{0.01, 1000.0};
inline constexpr ValueRange kWaypointReach{0.0, 1000.0};
inline constexpr int kMinLegs = 1;
inline constexpr int kMaxLegs = 16;
inline constexpr ValueRange kHipRadius{0.0, 100.0};
inline constexpr ValueRange kRestRadius{0.0, 100.0};
inline constexpr ValueRange kZoneRadius{0.01, 100.0};
inline constexpr ValueRange kStepHeight{0.001, 100.0};
inline constexpr ValueRange kGravity{0.001, 1000.0};
inline constexpr ValueRange kSwingSpeed{0.001, 1000.0};
inline constexpr ValueRange kMass{0.001, 1e6};
inline constexpr ValueRange kCoordinate{-1e6, 1e6};  // positions, targets, ring and trees
inline constexpr ValueRange kHeading{-1e6, 1e6};     // radians
inline constexpr ValueRange kRingRadius{0.01, 1e6};
inline constexpr ValueRange kTreeRadius{0.0, 1000.0};
inline constexpr ValueRange kDt{0.0001, 1.0};  // frames per step
// Seeds up to 2^53 - 1, so that every JSON reader keeps them exact.
inline constexpr std::int64_t kMaxSeed = (std::int64_t{1} << 53) - 1;
// Bugs of one world: a bug of six legs takes about 800 bytes while it is stepped (measured with
// motionlab-cli simulate --bugs), so the limit is about 0.8 GB.
inline constexpr std::size_t kMaxBugs = 1'000'000;
inline constexpr std::size_t kBugBytes = 800;
inline constexpr std::size_t kMaxTrees = 1'000'000;
inline constexpr std::size_t kMaxWaypoints = 10'000'000;     // in the whole world
inline constexpr std::size_t kMaxPathKeyPoses = 10'000'000;  // in the whole world
inline constexpr ValueRange kPathSpeed = kGuideSpeed;        // length per frame along a path
inline constexpr std::size_t kMaxRecordingSteps = 10'000'000;
}  // namespace bug_limits

// The mass a bug has when its spec gives none: sumo bugs are heavier by default.
inline constexpr double kDefaultMass = 1.0;
inline constexpr double kDefaultSumoMass = 2.0;

// [SECTION] Parameters: physics, gait, the step

// Who a bug's attractor is (docs/bugs.md, "Behaviours").
enum class Behavior : std::uint8_t {
    Idle,        // no attractor: only repulsion and friction act
    Controlled,  // its target: a point, waypoints visited in turn, or the editor's mouse
    Aggressive,  // the head of the nearest bug within the vicinity
    Submissive,  // the tail of the nearest bug in the vicinity in front of it, heading its way
    Sumo,        // a constant pull towards the centre of the nearest bug still in the ring
};
inline constexpr Behavior kBehaviors[] = {Behavior::Idle, Behavior::Controlled,
                                          Behavior::Aggressive, Behavior::Submissive,
                                          Behavior::Sumo};

// How the phase of a swing is mapped before it places the foot (docs/bugs.md, "Swing").
enum class SwingMapping : std::uint8_t {
    Linear,      // the lecture's: constant horizontal speed and free fall
    Smoothstep,  // 3s^2 - 2s^3: eases in and out
    Sine,        // (1 - cos(pi s)) / 2: eases in and out
};
inline constexpr SwingMapping kSwingMappings[] = {SwingMapping::Linear, SwingMapping::Smoothstep,
                                                  SwingMapping::Sine};

// Which legs may lift together (docs/bugs.md, "Coordination").
enum class LegCoordination : std::uint8_t {
    Independent,     // the lecture's: each foot steps when it leaves its zone
    NoNeighborLift,  // a foot may not lift while a neighbour on the hip ring is up
    Tripod,          // even and odd legs lift as two groups, in turn
};
inline constexpr LegCoordination kLegCoordinations[] = {
    LegCoordination::Independent, LegCoordination::NoNeighborLift, LegCoordination::Tripod};

// How a controlled bug's attractor follows its target (docs/bugs.md, "Guides"). Other
// behaviours keep the mode unused.
enum class SteeringMode : std::uint8_t {
    Guided,  // a guide walks towards the target at guideSpeed and stays within guideLead of the
             // head, so the spring never breaks
    Spring,  // the lecture's raw spring: the attractor is the target itself, and the spring
             // breaks (no pull at all) while the target is farther than attractionRadius
};
inline constexpr SteeringMode kSteeringModes[] = {SteeringMode::Guided, SteeringMode::Spring};

// The names used in presets and the UI ("idle", "controlled", ..., "guided", "spring"), and back
// (nothing for an unknown name; names are case-sensitive).
std::string_view behaviorName(Behavior behavior);
std::optional<Behavior> behaviorFromName(std::string_view name);
std::string_view swingMappingName(SwingMapping mapping);
std::optional<SwingMapping> swingMappingFromName(std::string_view name);
std::string_view legCoordinationName(LegCoordination coordination);
std::optional<LegCoordination> legCoordinationFromName(std::string_view name);
std::string_view steeringModeName(SteeringMode mode);
std::optional<SteeringMode> steeringModeFromName(std::string_view name);

// The body's parameters. The lecture's R_d and A_d are unit-stiffness springs; a gain scales
// one into a force (mass x length / frame^2), and the force is divided by the bug's mass.
// Defaults are the lecture's values where it gives them (R_5, A_3, unit gains); the rest are
// chosen in docs/bugs.md.
struct BugPhysics {
    double repulsionRadius = 5.0;   // d of R_d: repulsion fades to 0 at this centre distance
    double repulsionGain = 1.0;     // force per unit of R_d
    double attractionRadius = 3.0;  // d of A_d: the spring breaks beyond it
    double attractionGain = 1.0;    // force per unit of A_d (a stiffness)
    double linearFriction = 0.1;    // v: speed lost per frame (length / frame^2)
    double angularFriction = 0.05;  // a0: angular speed lost per frame (radians / frame^2)
    double vicinity = 10.0;         // how far aggressive, submissive and sumo bugs look
    double followGap = 0.0;         // a submissive bug's head aims this far short of the tail
    double sumoPull = 0.3;          // a sumo bug pulls with force mass x sumoPull
    double guideSpeed = 0.2;        // how fast a controlled bug's guide walks (length / frame)
    double chaseSpeed = 0.3;     // the same for aggressive and submissive bugs: faster, to catch up
    double guideLead = 2.0;      // how far a guide may run ahead of the head
    double waypointReach = 1.0;  // a head this close to a waypoint has reached it

    bool operator==(const BugPhysics&) const = default;
};

// The feet. Legs are numbered around the hip ring, anticlockwise from just left of the tail
// seen from above; leg i's hip is at angle 2 pi (i + 1/2) / legs from the heading.
struct GaitParams {
    int legs = 6;
    double hipRadius = 0.8;    // hips on a circle of this radius around the centre
    double restRadius = 1.8;   // rest points g on the floor this far from the centre, past each hip
    double zoneRadius = 0.5;   // the reachable zone Z: a disc of this radius around g
    double stepHeight = 0.3;   // the highest a swing may lift the foot
    double gravity = 0.1;      // pulls a swinging foot down (length / frame^2)
    double swingSpeed = 0.25;  // the slowest horizontal speed of a swing (length / frame)
    SwingMapping mapping = SwingMapping::Linear;
    LegCoordination coordination = LegCoordination::Independent;

    bool operator==(const GaitParams&) const = default;
};

// Everything stepWorld needs besides the world itself.
struct BugParams {
    BugPhysics physics;
    GaitParams gait;
    double dt = 1.0;  // frames per step; 1 is the lecture's step

    bool operator==(const BugParams&) const = default;
};

// The numeric parameters by name, with their ranges: the one table that validate() (whose errors
// name the field), the preset's bugs section (whose keys these names are) and an editor's sliders
// share, so that a parameter's name and range are written once. Integers and enums (legs, mapping,
// coordination) are not in these tables.
template <class Params>
struct NumberField {
    std::string_view name;
    double Params::*member;
    ValueRange range;
};
inline constexpr NumberField<BugPhysics> kPhysicsFields[] = {
    {"repulsion_radius", &BugPhysics::repulsionRadius, bug_limits::kInteractionRadius},
    {"repulsion_gain", &BugPhysics::repulsionGain, bug_limits::kGain},
    {"attraction_radius", &BugPhysics::attractionRadius, bug_limits::kInteractionRadius},
    {"attraction_gain", &BugPhysics::attractionGain, bug_limits::kGain},
    {"linear_friction", &BugPhysics::linearFriction, bug_limits::kFriction},
    {"angular_friction", &BugPhysics::angularFriction, bug_limits::kFriction},
    {"vicinity", &BugPhysics::vicinity, bug_limits::kVicinity},
    {"follow_gap", &BugPhysics::followGap, bug_limits::kFollowGap},
    {"sumo_pull", &BugPhysics::sumoPull, bug_limits::kSumoPull},
    {"guide_speed", &BugPhysics::guideSpeed, bug_limits::kGuideSpeed},
    {"chase_speed", &BugPhysics::chaseSpeed, bug_limits::kGuideSpeed},
    {"guide_lead", &BugPhysics::guideLead, bug_limits::kGuideLead},
    {"waypoint_reach", &BugPhysics::waypointReach, bug_limits::kWaypointReach},
};
inline constexpr NumberField<GaitParams> kGaitFields[] = {
    {"hip_radius", &GaitParams::hipRadius, bug_limits::kHipRadius},
    {"rest_radius", &GaitParams::restRadius, bug_limits::kRestRadius},
    {"zone_radius", &GaitParams::zoneRadius, bug_limits::kZoneRadius},
    {"step_height", &GaitParams::stepHeight, bug_limits::kStepHeight},
    {"gravity", &GaitParams::gravity, bug_limits::kGravity},
    {"swing_speed", &GaitParams::swingSpeed, bug_limits::kSwingSpeed},
};

// [SECTION] The document form: BugWorldSpec

struct Ring {
    Vec2 center{0.0, 0.0};
    double radius = 15.0;

    bool operator==(const Ring&) const = default;
};

// A static repeller: it pushes a bug whose centre is within repulsionRadius of its bark.
struct Tree {
    Vec2 position{0.0, 0.0};
    double radius = 1.0;

    bool operator==(const Tree&) const = default;
};

// A key pose of a path: a point on the floor and a heading.
struct PathKeyPose {
    Vec2 position{0.0, 0.0};
    double heading = 0.0;  // radians from +x towards +y

    bool operator==(const PathKeyPose&) const = default;
};

// A path for a controlled bug to follow: key poses joined by twists, the lecture's 2D polyscrew
// (motion/polytwist.h), open or closed. core/drive walks it: at step k the bug's target is the
// point at arc length speed x dt x k along the path of the twists' origin from key pose 0, held
// at the last key pose of an open path, wrapping round a closed one. Plain data: core/bugs knows
// nothing of twists.
struct BugPath {
    std::vector<PathKeyPose> keyPoses;  // at least 2
    bool closed = false;                // true joins the last key pose back to the first
    double speed = 0.2;                 // length per frame along the path

    bool operator==(const BugPath&) const = default;
};

// One bug as the user places it.
struct BugSpec {
    Behavior behavior = Behavior::Idle;
    double mass = kDefaultMass;
    Vec2 position{0.0, 0.0};
    double heading = 0.0;                          // radians from +x towards +y
    SteeringMode steering = SteeringMode::Guided;  // used by controlled bugs only
    // A controlled bug's goal: one target, waypoints visited in turn (then from the first
    // again), or a path that core/drive walks it along. At most one of the three is set; other
    // behaviours keep them unused.
    std::optional<Vec2> target;
    std::vector<Vec2> waypoints;
    std::optional<BugPath> path;

    bool operator==(const BugSpec&) const = default;
};

// A controlled bug's targets step by step, as recorded while a user steered it, for core/drive
// to replay: before step k (k < targets.size()) the bug's target is targets[k], or none. After
// the last entry the target stays as the last entry left it.
struct BugRecording {
    std::size_t bug = 0;                       // the id of the bug it drives: controlled, no path
    std::vector<std::optional<Vec2>> targets;  // one a step; none: no target that step

    bool operator==(const BugRecording&) const = default;
};

// A whole bug world as a preset's "bugs" section holds it (docs/presets.md).
struct BugWorldSpec {
    std::optional<Ring> ring;  // no ring: no bug is ever out, and there is no match
    std::vector<Tree> trees;
    BugPhysics physics;
    GaitParams gait;
    std::vector<BugSpec> bugs;              // a bug's id is its index
    std::optional<BugRecording> recording;  // replayed by core/drive
    std::uint64_t seed = 0;                 // places the feet (and the bugs of randomWorldSpec)
    double dt = 1.0;

    BugParams params() const { return BugParams{physics, gait, dt}; }
    bool operator==(const BugWorldSpec&) const = default;
};

// [SECTION] Validation

// Checks every value against its range (and NaN), the enums, the sizes, and the stability of
// the head's spring for each bug: dt^2 x attraction gain < 2 x mass (docs/bugs.md,
// "Integration"); at most one of a bug's target, waypoints and path, and at least 2 key poses
// on a path; a recording's bug exists, is controlled and follows no path. The first problem
// found, or nothing; its field is the path inside the preset's "bugs" section (such as
// "bugs[2].path.keyposes[1][2]" or "recording.bug"). O(bugs + trees + waypoints + path key
// poses + recorded steps); validate(params) allocates nothing unless it finds an error.
std::optional<FieldError> validate(const BugPhysics& physics);
std::optional<FieldError> validate(const GaitParams& gait);
std::optional<FieldError> validate(const BugParams& params);
std::optional<FieldError> validate(const BugWorldSpec& spec);

}  // namespace motionlab
