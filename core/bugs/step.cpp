// One step of the bug world, phase after phase: the snapshot of the start-of-step poses, the
// grids, pass A by grid slot (each bug's repellers and chosen neighbour, from the snapshot only),
// pass B by id (steering, forces, semi-implicit Euler, the feet, the ring), then the match. The
// candidate gathers, the key sorting network and the prefetching that pass A uses are rooms of
// their own: slot_gather.h, sort_keys.h, prefetch.h.
// [SECTION] Buffers
// [SECTION] Snapshot: the start-of-step poses, by id and by grid slot
// [SECTION] One bug's step
// [SECTION] stepWorld
#include "bugs/step.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "bugs/behaviors.h"
#include "bugs/forces.h"
#include "bugs/gait.h"
#include "bugs/grid.h"
#include "bugs/prefetch.h"
#include "bugs/ring.h"
#include "bugs/sin_cos.h"
#include "bugs/slot_gather.h"
#include "bugs/sort_keys.h"
#include "math/parallel.h"

namespace motionlab {

// [SECTION] Buffers

namespace {

// What a bug's neighbours do to it this step, found in pass A: the sum of R_d over bugs and
// trees (before the gain), and the point its behaviour goes for on the bug it chose, if it
// chose one (else goalX is a NaN). Half a cache line: pass A writes it where the bug's id puts
// it, and one that straddled two lines would cost two.
struct alignas(32) NeighborEffect {
    double repulsionX = 0.0, repulsionY = 0.0;
    double goalX = 0.0, goalY = 0.0;

    bool hasGoal() const { return goalX == goalX; }  // not a NaN
};

// Each thread's lists for the bug it is working on. candidates and bugs are buffers, not lists:
// their sizes are their capacities, and the gathers count what they hold. Cache lines of their
// own: the trees' list changes size for every bug, and a neighbour's lists on the same line
// would be evicted from its thread's cache each time.
struct alignas(64) ThreadScratch {
    std::vector<std::uint32_t> candidates;  // slots within the vicinity
    std::vector<std::uint64_t> bugs;        // the bugs within R: id << 32 | slot
    std::vector<std::uint64_t> trees;       // the trees within reach: their indices
};

// What else a neighbour's choice needs, a byte a bug: its behaviour, and whether it is out.
constexpr std::uint8_t kOutFlag = 0x80;

// A heading no bug has (a NaN), marking cache entries that hold nothing yet.
constexpr std::uint64_t kNoHeading = 0x7FF8DEADBEEF0000ULL;

}  // namespace

struct BugStepBuffers {
    // By bug id. cosHeading[i] and sinHeading[i] belong to the heading whose bits are
    // trigHeading[i]: a bug that has not turned needs no new cosine and sine.
    std::vector<Vec2> positions;
    std::vector<std::uint64_t> trigHeading;
    std::vector<double> cosHeading, sinHeading;
    std::vector<std::uint8_t> flags;  // behaviour | kOutFlag
    // By slot of the grid (bugs sorted by bucket, which locally is by cell, row by row): the
    // start-of-step snapshot that neighbours read, contiguous for each row of cells. The bug in
    // slot s is grid.items[s].
    UniformGrid grid;
    std::vector<SlotBody> slotBody;
    std::vector<std::uint8_t> slotFlags;  // behaviour | kOutFlag
    // Pass A's results, by bug id: what its neighbours do to each bug.
    std::vector<NeighborEffect> effect;
    // Trees, in a grid of their own.
    std::vector<Vec2> treePositions;
    UniformGrid treeGrid;
    std::vector<ThreadScratch> threads;
};

BugScratch::BugScratch() = default;
BugScratch::~BugScratch() = default;
BugScratch::BugScratch(const BugScratch&) {}
BugScratch& BugScratch::operator=(const BugScratch&) {
    return *this;  // scratch is not state: keep this world's buffers
}
BugScratch::BugScratch(BugScratch&&) noexcept = default;
BugScratch& BugScratch::operator=(BugScratch&&) noexcept = default;
BugStepBuffers& BugScratch::get() {
    if (!buffers_) buffers_ = std::make_unique<BugStepBuffers>();
    return *buffers_;
}

namespace {

// Below this many bugs a step runs on one thread: waking the others costs more than it saves.
constexpr std::size_t kParallelBugs = 256;
// The most threads a step uses.
constexpr int kMaxTeam = 64;
// Candidates a thread's buffer holds before it grows (doubling): a crowd of a thousand bugs
// within one query's cells.
constexpr std::size_t kCandidateRoom = 1024;
// Slots handed out at a time in pass A.
constexpr std::size_t kPassAGrain = 512;
// Bugs within R of one bug before its list grows (doubling).
constexpr std::size_t kRepellerRoom = 256;
// Trees in range of one bug before the list grows.
constexpr std::size_t kTreeRoom = 64;

// heading in [-pi, pi]: remainder(heading, 2 pi), which is exact. For pi < |h| < 8 (the usual
// case, just past +-pi) that is h -+ 2 pi, also exact (Sterbenz: pi <= |h| <= 4 pi), so the same
// number without the call.
double wrapHeading(double heading) {
    constexpr double kTwoPi = 2.0 * kPi;
    if (heading >= -kPi && heading <= kPi) return heading;
    if (heading > kPi && heading < 8.0) return heading - kTwoPi;
    if (heading < -kPi && heading > -8.0) return heading + kTwoPi;
    return std::remainder(heading, kTwoPi);
}

// [SECTION] Snapshot: the start-of-step poses, by id and by grid slot

// Fills positions and the cosine and sine of every heading; true if some bug searches for
// its nearest neighbour (then the grid's cells must cover the vicinity too).
bool snapshotBodies(const BugWorld& world, BugStepBuffers& b, int team) {
    const std::size_t n = world.bodies.size();
    b.positions.resize(n);
    b.trigHeading.resize(n, kNoHeading);
    b.cosHeading.resize(n);
    b.sinHeading.resize(n);
    b.flags.resize(n);
    std::array<bool, kMaxTeam> searching{};  // per chunk; or-ed below
    const auto chunks = static_cast<std::size_t>(team);
    parallelFor(chunks, team, [&](std::size_t c) {
        for (std::size_t i = chunkBegin(n, chunks, c); i < chunkBegin(n, chunks, c + 1); ++i) {
            const BugBody& body = world.bodies[i];
            b.positions[i] = Vec2(body.x, body.y);
            const auto bits = std::bit_cast<std::uint64_t>(body.heading);
            if (b.trigHeading[i] != bits) {
                const SinCos sc = sinCos(body.heading);
                b.cosHeading[i] = sc.cos;
                b.sinHeading[i] = sc.sin;
                b.trigHeading[i] = bits;
            }
            b.flags[i] = static_cast<std::uint8_t>(static_cast<std::uint8_t>(body.behavior) |
                                                   (world.outStep[i] >= 0 ? kOutFlag : 0));
            searching[c] = searching[c] || searchesForNearest(body.behavior);
        }
    });
    for (std::size_t c = 0; c < chunks; ++c)
        if (searching[c]) return true;
    return false;
}

// Writes each bug's snapshot into its slot: read in id order, written where the grid put it.
void scatterSlots(const BugWorld& world, BugStepBuffers& b, int team) {
    const std::size_t n = world.bodies.size();
    b.slotBody.resize(n + 1);  // one past the last slot, for gatherWithin to read
    b.slotBody[n] = SlotBody{0.0, 0.0, 1.0, 0.0};
    b.slotFlags.resize(n);
    b.effect.resize(n);
    parallelFor(n, team, [&](std::size_t i) {
        // The line of the slot record written a few bugs on, as good as at random by id.
        if (i + kPrefetchAhead < n)
            prefetchForWrite(&b.slotBody[b.grid.slotOf[i + kPrefetchAhead]]);
        const std::uint32_t slot = b.grid.slotOf[i];
        b.slotBody[slot] =
            SlotBody{b.positions[i].x, b.positions[i].y, b.cosHeading[i], b.sinHeading[i]};
        b.slotFlags[slot] = b.flags[i];
    });
}

// The grid of trees, with cells that cover the reach of the largest tree; its largest radius.
double buildTreeGrid(const BugWorld& world, BugStepBuffers& b, double repulsionRadius,
                     bool bruteForce) {
    double largest = 0.0;
    b.treePositions.resize(world.trees.size());
    for (std::size_t t = 0; t < world.trees.size(); ++t) {
        b.treePositions[t] = world.trees[t].position;
        largest = std::max(largest, world.trees[t].radius);
    }
    buildGrid(b.treeGrid, b.treePositions, repulsionRadius + largest, 1, bruteForce);
    return largest;
}

// [SECTION] One bug's step

struct StepContext {
    BugWorld& world;
    BugStepBuffers& b;
    const BugParams& params;
    const StepOptions& options;
    LegLayout layout;
    double largestTree = 0.0;
    std::int64_t stepAfter = 0;  // the step this one completes
};

// The sum of R_{d + radius} over the trees in range, in increasing index: a tree pushes a bug
// whose centre is within d of its bark. A centre on a tree's centre is pushed along +x.
Vec2 treeRepulsion(const StepContext& ctx, double x, double y, std::vector<std::uint64_t>& list) {
    const std::vector<Tree>& trees = ctx.world.trees;
    const double radius = ctx.params.physics.repulsionRadius;
    const auto offset = [&](std::uint64_t t) {
        return Vec2(x - trees[t].position.x, y - trees[t].position.y);
    };
    list.clear();
    forEachCandidate(ctx.b.treeGrid, x, y, radius + ctx.largestTree, [&](std::uint32_t slot) {
        const std::uint32_t t = ctx.b.treeGrid.items[slot];
        const Vec2 d = offset(t);
        const double reach = radius + trees[t].radius;
        if (d.x * d.x + d.y * d.y < reach * reach) list.push_back(t);
    });
    const std::size_t count = list.size();
    list.resize(count + 8);  // sortKeys's room
    sortKeys(list.data(), count);
    double rx = 0.0, ry = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
        const Vec2 d = offset(list[k]);
        const double reach = radius + trees[list[k]].radius;
        if (d.x == 0.0 && d.y == 0.0) {
            rx += reach;
            continue;
        }
        const Vec2 push = repulsionProfile(d, reach);
        rx += push.x;
        ry += push.y;
    }
    return Vec2(rx, ry);
}

// Pass A, for the bug in one slot, reading only the snapshot: its repellers within R, summed
// in increasing id, and the nearest bug its behaviour may choose within the vicinity. Slots
// follow the grid's cells, so neighbouring slots scan the same, cached, cells. Made once per
// behaviour (kBehavior, which the bug's is), so that its tests are decided when compiling:
// behaviours vary from slot to slot as good as at random, and a branch on one per test would
// be mispredicted often.
template <Behavior kBehavior>
void findNeighborEffectAs(const StepContext& ctx, std::size_t slot, ThreadScratch& scratch) {
    BugStepBuffers& b = ctx.b;
    const BugPhysics& physics = ctx.params.physics;
    const auto me = static_cast<std::uint32_t>(slot);
    const SlotBody* bodies = b.slotBody.data();
    const std::uint8_t* flags = b.slotFlags.data();
    const std::uint32_t* ids = b.grid.items.data();
    const std::uint32_t self = ids[slot];
    const double x = bodies[slot].x, y = bodies[slot].y;
    const double cosA = bodies[slot].cosHeading, sinA = bodies[slot].sinHeading;
    constexpr Behavior behavior = kBehavior;
    const auto isOut = [&](std::uint32_t other) { return (flags[other] & kOutFlag) != 0; };
    const bool searching =
        searchesForNearest(behavior) && !(behavior == Behavior::Sumo && isOut(me));
    const double radius = physics.repulsionRadius, radius2 = radius * radius;
    const double vicinity2 = physics.vicinity * physics.vicinity;
    NearestBug nearest;
    // Within R: the repellers, the bug itself left out (it is one of the candidates, at
    // distance 0: the gather drops it without a branch).
    std::size_t count = 0;
    forEachCandidateSpan(b.grid, x, y, radius, [&](std::uint32_t begin, std::uint32_t end) {
        const std::size_t room = count + (end - begin) + 8;  // 8: sortKeys's network
        if (scratch.bugs.size() < room)
            scratch.bugs.resize(std::max(2 * scratch.bugs.size(), room));
        count =
            gatherRepellers(bodies, ids, begin, end, me, x, y, radius2, scratch.bugs.data(), count);
    });
    // The sum of R_d over them in increasing id, and the nearest choosable one if it is that
    // close. Coincident centres, which have no direction, push the higher id along +x and the
    // lower along -x.
    std::uint64_t* repellers = scratch.bugs.data();
    sortKeys(repellers, count);
    Vec2 repulsion(0.0, 0.0);
    for (std::size_t k = 0; k < count; ++k) {
        const auto id = static_cast<std::uint32_t>(repellers[k] >> 32);
        const auto other = static_cast<std::uint32_t>(repellers[k]);
        const double dx = x - bodies[other].x, dy = y - bodies[other].y;
        if (dx == 0.0 && dy == 0.0) {
            repulsion.x += self > id ? radius : -radius;
        } else {
            const Vec2 push = repulsionProfile(Vec2(dx, dy), radius);
            repulsion.x += push.x;
            repulsion.y += push.y;
        }
        if (searching) {
            const double d2 = dx * dx + dy * dy;
            const bool choosable =
                (d2 < vicinity2) & mayChoose(behavior, -dx, -dy, cosA, sinA,
                                             bodies[other].cosHeading, bodies[other].sinHeading,
                                             isOut(other));
            if (choosable) nearest.offer(id, other, d2);
        }
    }
    // Only when none was, the rest of the vicinity. Every bug nearer than one found within R is
    // within R, so this gives the nearest of the whole vicinity, with less scanning.
    if (searching && !nearest.found() && physics.vicinity > radius) {
        // The candidates within the vicinity first (as within R), then the choice among them.
        const SearchBox box = searchBox(behavior, x, y, cosA, sinA, physics.vicinity);
        std::size_t within = 0;
        forEachCandidateSpanInBox(
            b.grid, box.x0, box.y0, box.x1, box.y1, [&](std::uint32_t begin, std::uint32_t end) {
                within =
                    gatherInto(scratch.candidates, bodies, begin, end, x, y, vicinity2, within);
            });
        for (std::size_t k = 0; k < within; ++k) {
            const std::uint32_t other = scratch.candidates[k];
            const double dx = x - bodies[other].x, dy = y - bodies[other].y;
            const bool choosable =
                (other != me) & mayChoose(behavior, -dx, -dy, cosA, sinA, bodies[other].cosHeading,
                                          bodies[other].sinHeading, isOut(other));
            if (choosable) nearest.offer(ids[other], other, dx * dx + dy * dy);
        }
    }
    NeighborEffect& effect = b.effect[self];
    // The record a few slots on will be written where its bug's id puts it, as good as at
    // random: ask for its line now, so that the write does not wait for it.
    if (slot + kPrefetchAhead < b.grid.items.size())
        prefetchForWrite(&b.effect[ids[slot + kPrefetchAhead]]);
    if (!ctx.world.trees.empty()) {
        const Vec2 trees = treeRepulsion(ctx, x, y, scratch.trees);
        repulsion.x += trees.x;
        repulsion.y += trees.y;
    }
    effect.repulsionX = repulsion.x;
    effect.repulsionY = repulsion.y;
    effect.goalX = std::numeric_limits<double>::quiet_NaN();
    if (nearest.found()) {
        const std::uint32_t k = nearest.slot;
        const Vec2 goal =
            goalOnBug(behavior, bodies[k].x, bodies[k].y, bodies[k].cosHeading,
                      bodies[k].sinHeading, Vec2(x + cosA, y + sinA), physics.followGap);
        effect.goalX = goal.x;
        effect.goalY = goal.y;
    }
}

void findNeighborEffect(const StepContext& ctx, std::size_t slot, ThreadScratch& scratch) {
    switch (static_cast<Behavior>(ctx.b.slotFlags[slot] & ~kOutFlag)) {
        case Behavior::Aggressive:
            return findNeighborEffectAs<Behavior::Aggressive>(ctx, slot, scratch);
        case Behavior::Submissive:
            return findNeighborEffectAs<Behavior::Submissive>(ctx, slot, scratch);
        case Behavior::Sumo:
            return findNeighborEffectAs<Behavior::Sumo>(ctx, slot, scratch);
        case Behavior::Idle:
        case Behavior::Controlled:
            break;
    }
    findNeighborEffectAs<Behavior::Idle>(ctx, slot, scratch);  // neither searches
}

// Pass B, for bug i, in id order: steering and attraction, forces, friction, position and ring,
// touching only bug i's own data (moveFeet then moves its feet).
void moveBug(const StepContext& ctx, std::size_t i) {
    BugWorld& world = ctx.world;
    BugStepBuffers& b = ctx.b;
    const BugPhysics& physics = ctx.params.physics;
    const double dt = ctx.params.dt;
    BugBody& body = world.bodies[i];
    const double cosA = b.cosHeading[i], sinA = b.sinHeading[i];
    const bool isOut = world.outStep[i] >= 0;
    const NeighborEffect& effect = b.effect[i];

    // 1 and 2. The attractor, then the forces: repulsion and attraction, over the mass.
    std::optional<Vec2> goal;
    if (effect.hasGoal()) goal = Vec2(effect.goalX, effect.goalY);
    const Attraction attraction =
        steer(body, cosA, sinA, isOut, goal, world.steering[i], world.waypoints, physics, dt);
    const double ax = (physics.repulsionGain * effect.repulsionX + attraction.fx) / body.mass;
    const double ay = (physics.repulsionGain * effect.repulsionY + attraction.fy) / body.mass;
    const double alpha = attraction.torque / body.mass;

    // 3 and 4. Velocity, friction, then position: semi-implicit Euler (or, to show why not,
    // explicit Euler, which moves with the velocity from before the forces).
    const double previousHeading = body.heading;
    const bool positionFirst = ctx.options.order == UpdateOrder::PositionThenVelocity;
    if (positionFirst) {
        body.x += dt * body.vx;
        body.y += dt * body.vy;
        body.heading += dt * body.omega;
    }
    body.vx += dt * ax;
    body.vy += dt * ay;
    body.omega += dt * alpha;
    applyLinearFriction(body.vx, body.vy, physics.linearFriction * dt);
    applyAngularFriction(body.omega, physics.angularFriction * dt);
    if (!positionFirst) {
        body.x += dt * body.vx;
        body.y += dt * body.vy;
        body.heading += dt * body.omega;
    }
    body.heading = wrapHeading(body.heading);

    // 5. The cosine and sine of the new heading, for the feet and the next step.
    double cosNew = cosA, sinNew = sinA;
    if (std::bit_cast<std::uint64_t>(body.heading) !=
        std::bit_cast<std::uint64_t>(previousHeading)) {
        const SinCos sc = sinCos(body.heading);
        cosNew = sc.cos;
        sinNew = sc.sin;
    }
    b.cosHeading[i] = cosNew;
    b.sinHeading[i] = sinNew;
    b.trigHeading[i] = std::bit_cast<std::uint64_t>(body.heading);

    // 6. The ring.
    if (world.ring && !isOut && outsideRing(*world.ring, body.x, body.y))
        world.outStep[i] = ctx.stepAfter;
}

// Pass B's last part, for bug i once moveBug has moved it: its feet, at the new pose.
void moveFeet(const StepContext& ctx, std::size_t i) {
    BugWorld& world = ctx.world;
    const auto legs = static_cast<std::size_t>(world.legsPerBug);
    updateFeet(world.bodies[i], ctx.b.cosHeading[i], ctx.b.sinHeading[i],
               std::span<Foot>(world.feet.data() + i * legs, legs),
               std::span<Swing>(world.swings.data() + i * legs, legs), ctx.layout, ctx.params.gait,
               ctx.params.dt);
}

}  // namespace

// [SECTION] stepWorld

std::optional<FieldError> stepWorld(BugWorld& world, const BugParams& params,
                                    const StepOptions& options) {
    if (auto e = validate(params)) return e;
    if (auto e = validateShape(world, params)) return e;
    BugStepBuffers& b = world.scratch.get();
    const std::size_t n = world.bodies.size();
    const int threads = options.threads > 0 ? options.threads : defaultThreadCount();
    const int team = n >= kParallelBugs ? std::clamp(threads, 1, kMaxTeam) : 1;
    const bool bruteForce = options.neighbors == NeighborSearch::BruteForce;

    const bool searching = snapshotBodies(world, b, team);
    const BugPhysics& physics = params.physics;
    // Cells of the largest radius queried, so that a query scans at most 3 x 3 cells
    // (docs/benchmarks.md says why not smaller ones).
    const double cell =
        searching ? std::max(physics.repulsionRadius, physics.vicinity) : physics.repulsionRadius;
    buildGrid(b.grid, b.positions, cell, team, bruteForce);
    scatterSlots(world, b, team);
    if (b.threads.size() < static_cast<std::size_t>(team)) {
        b.threads.resize(static_cast<std::size_t>(team));
        // Room for a crowd, so that the lists rarely grow after the first steps.
        for (ThreadScratch& t : b.threads) {
            if (t.candidates.size() < kCandidateRoom) t.candidates.resize(kCandidateRoom);
            if (t.bugs.size() < kRepellerRoom) t.bugs.resize(kRepellerRoom);
            t.trees.reserve(kTreeRoom);
        }
    }

    StepContext ctx{world, b, params, options, legLayout(params.gait)};
    ctx.largestTree = buildTreeGrid(world, b, physics.repulsionRadius, bruteForce);
    ctx.stepAfter = world.step + 1;
    // Pass A by slot, then (every bug's effect known) pass B by id. Pass A's cost follows the
    // crowding, which varies along the slots, so its runs go to whichever thread is free; each
    // thread has its own scratch lists.
    parallelForDynamic(n, team, kPassAGrain, [&](std::size_t slot, int thread) {
        findNeighborEffect(ctx, slot, b.threads[static_cast<std::size_t>(thread)]);
    });
    parallelFor(n, team, [&](std::size_t i) {
        moveBug(ctx, i);
        moveFeet(ctx, i);
    });

    world.step = ctx.stepAfter;
    updateMatch(world);
    return std::nullopt;
}

}  // namespace motionlab
