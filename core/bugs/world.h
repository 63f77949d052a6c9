// Walking bugs, the runtime form (docs/bugs.md): flat arrays that stepWorld (bugs/step.h) walks,
// built from a BugWorldSpec by makeWorld (bugs/make_world.h). Plain data: clients read it all.
// [SECTION] Bodies, steering, feet, the match
// [SECTION] The world
// [SECTION] Validating, hashing, editing
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "bugs/spec.h"
#include "math/types.h"
#include "text/field_error.h"

namespace motionlab {

// [SECTION] Bodies, steering, feet, the match

// A bug's body: what the forces change. 64 bytes, one cache line.
struct BugBody {
    double x = 0.0, y = 0.0;  // centre on the floor
    double heading = 0.0;     // a, radians; stepWorld keeps it in [-pi, pi] once it turns
    double vx = 0.0, vy = 0.0;
    double omega = 0.0;  // a', radians per frame
    double mass = kDefaultMass;
    Behavior behavior = Behavior::Idle;
    std::uint8_t nextTripodGroup = 0;  // the group that lifts next under LegCoordination::Tripod
};

// Where a bug is heading for. The guide is the attractor p of controlled, aggressive and
// submissive bugs: it walks towards the goal at guideSpeed (chaseSpeed for aggressive and
// submissive bugs) and stays within guideLead of the head (docs/bugs.md, "Guides"), or, for a
// controlled bug whose mode is SteeringMode::Spring, is the target itself.
struct BugSteering {
    double guideX = 0.0, guideY = 0.0;
    double targetX = 0.0, targetY = 0.0;  // a controlled bug's current goal, if hasTarget
    std::uint32_t waypointBegin = 0;      // this bug's waypoints in BugWorld::waypoints
    std::uint32_t waypointCount = 0;
    std::uint32_t waypointIndex = 0;  // the waypoint that is the target
    bool hasTarget = false;
    SteeringMode mode = SteeringMode::Guided;  // used by controlled bugs only
};

enum class FootState : std::uint8_t { ToeDown, ToeUp };

// A foot's world position, always current: on the floor (z = 0) and fixed while toe-down.
struct Foot {
    double x = 0.0, y = 0.0, z = 0.0;
    FootState state = FootState::ToeDown;
};

// The swing of a toe-up foot, in its hip's frame (origin at the hip's point on the floor, axes
// of the body). Kept after landing: target is then where the foot landed.
struct Swing {
    double startX = 0.0, startY = 0.0;    // where the foot lifted off
    double targetX = 0.0, targetY = 0.0;  // where it lands
    double duration = 0.0;                // frames
    double elapsed = 0.0;                 // frames since lift-off
};

// The user's side (every bug that is not sumo) against the sumo bugs.
enum class MatchWinner : std::uint8_t { None, User, Sumo, Draw };
std::string_view matchWinnerName(MatchWinner winner);  // "none", "user", "sumo", "draw"

// A match is held when the world has a ring and bugs on both sides. It ends at the first step
// after which one side has no bug left in the ring.
struct MatchResult {
    MatchWinner winner = MatchWinner::None;  // None: no match, or not over yet
    std::int64_t endStep = -1;               // the step it ended at, -1 while not over
};

// Scratch that stepWorld reuses between steps (grids, caches): derived data, never state, so
// stateHash ignores it and a copy of a world starts without any. Grown to size on the first
// steps; after that a step allocates nothing.
struct BugStepBuffers;
class BugScratch {
  public:
    BugScratch();
    ~BugScratch();
    BugScratch(const BugScratch&);
    BugScratch& operator=(const BugScratch&);
    BugScratch(BugScratch&&) noexcept;
    BugScratch& operator=(BugScratch&&) noexcept;
    BugStepBuffers& get();  // created on first use

  private:
    std::unique_ptr<BugStepBuffers> buffers_;
};

// [SECTION] The world

// The world stepWorld advances: plain data. Bug i is bodies[i], steering[i], outStep[i] and
// feet (and swings) [i * legsPerBug, (i + 1) * legsPerBug). Clients may read everything and
// edit bodies and targets between steps (setTarget, and finite values within the ranges above).
struct BugWorld {
    std::optional<Ring> ring;
    std::vector<Tree> trees;
    std::vector<Vec2> waypoints;  // every bug's waypoints, bug after bug

    std::vector<BugBody> bodies;
    std::vector<BugSteering> steering;
    std::vector<std::int64_t> outStep;  // the step after which the bug was out; -1 while in

    int legsPerBug = 0;
    std::vector<Foot> feet;
    std::vector<Swing> swings;

    std::int64_t step = 0;  // steps taken
    MatchResult match;

    BugScratch scratch;  // for stepWorld

    std::size_t bugCount() const { return bodies.size(); }
};

// [SECTION] Validating, hashing, editing

// The world's bodies, targets, ring and trees against the rules of validate(spec) and params
// (for a world a client has edited). O(bugs + trees).
std::optional<FieldError> validate(const BugWorld& world, const BugParams& params);
// Whether the world's arrays fit together and its legs per bug match params.gait.legs: what
// stepWorld checks before every step. O(1).
std::optional<FieldError> validateShape(const BugWorld& world, const BugParams& params);

// Gives bug a single target (the editor's mouse), replacing its waypoints, or none (no
// attractor for a controlled bug). A target that is not finite is ignored. O(1).
void setTarget(BugWorld& world, std::size_t bug, std::optional<Vec2> target);

// FNV-1a (64-bit) over the bits of the state: step, match, and every field of the bodies,
// steering, out steps, feet and swings, in order. Equal hashes: bit-identical worlds. Fields
// added after version 1 are hashed only when they differ from their default, so that the
// hashes of older worlds stay what they were (BugSteering::mode, only when it is not Guided).
std::uint64_t stateHash(const BugWorld& world);

}  // namespace motionlab
