// The bug body's naive physics: force profiles, friction, the integration order, soft overlap,
// behaviours, the ring and the match, and robustness over many steps.
// [SECTION] Profiles and friction
// [SECTION] Integration order
// [SECTION] Soft overlap
// [SECTION] Behaviours
// [SECTION] Ring and match
// [SECTION] Time step and robustness
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "bugs/forces.h"
#include "bugs/ring.h"
#include "support/bugs_support.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// No friction: what the lecture's model does on its own.
BugWorldSpec frictionless() {
    BugWorldSpec spec;
    spec.physics.linearFriction = 0.0;
    spec.physics.angularFriction = 0.0;
    return spec;
}

}  // namespace

// [SECTION] Profiles and friction

TEST(BugForces, RepulsionFadesLinearlyToZeroAtItsRadiusAndPushesAway) {
    for (const double r : {0.5, 2.0, 4.0, 4.99}) {
        const Vec2 v(0.6 * r, -0.8 * r);  // length r
        const Vec2 push = repulsionProfile(v, 5.0);
        EXPECT_NEAR(std::hypot(push.x, push.y), 5.0 - r, 1e-12) << r;
        EXPECT_NEAR(push.x / (5.0 - r), 0.6, 1e-12);
        EXPECT_NEAR(push.y / (5.0 - r), -0.8, 1e-12);
    }
    EXPECT_EQ(repulsionProfile(Vec2(5.0, 0.0), 5.0), Vec2(0.0, 0.0));
    EXPECT_EQ(repulsionProfile(Vec2(3.0, 4.0), 5.0), Vec2(0.0, 0.0));  // |V| = 5 exactly
    EXPECT_EQ(repulsionProfile(Vec2(30.0, 40.0), 5.0), Vec2(0.0, 0.0));
    EXPECT_EQ(repulsionProfile(Vec2(0.0, 0.0), 5.0), Vec2(0.0, 0.0));  // no direction
}

TEST(BugForces, AttractionIsTheSpringVectorUntilItBreaksAtItsRadius) {
    EXPECT_EQ(attractionProfile(Vec2(1.0, -2.0), 3.0), Vec2(1.0, -2.0));
    EXPECT_EQ(attractionProfile(Vec2(2.99, 0.0), 3.0), Vec2(2.99, 0.0));
    EXPECT_EQ(attractionProfile(Vec2(0.0, 3.0), 3.0), Vec2(0.0, 0.0));  // breaks at d
    EXPECT_EQ(attractionProfile(Vec2(2.4, 1.8), 3.0), Vec2(0.0, 0.0));  // |V| = 3
    EXPECT_EQ(attractionProfile(Vec2(10.0, 0.0), 3.0), Vec2(0.0, 0.0));
    // The magnitude grows with the distance up to the break.
    double last = 0.0;
    for (double r = 0.1; r < 3.0; r += 0.1) {
        const Vec2 a = attractionProfile(Vec2(r, 0.0), 3.0);
        EXPECT_GT(a.x, last);
        last = a.x;
    }
}

TEST(BugForces, FrictionNeverReversesAVelocityAndRemovesExactlyItsLoss) {
    Random rng(5);
    for (int i = 0; i < 10000; ++i) {
        const double vx0 = rng.uniform(-3, 3), vy0 = rng.uniform(-3, 3);
        const double loss = rng.uniform(0, 2);
        double vx = vx0, vy = vy0;
        applyLinearFriction(vx, vy, loss);
        // The same direction (or zero), never longer.
        EXPECT_GE(vx * vx0, 0.0);
        EXPECT_GE(vy * vy0, 0.0);
        EXPECT_NEAR(vx * vy0 - vy * vx0, 0.0, 1e-12);
        const double before = std::hypot(vx0, vy0), after = std::hypot(vx, vy);
        EXPECT_NEAR(after, std::max(0.0, before - loss), 1e-12);
        if (before < loss) {
            EXPECT_EQ(after, 0.0);
        }

        const double w0 = rng.uniform(-1, 1);
        double w = w0;
        applyAngularFriction(w, loss / 4);
        EXPECT_GE(w * w0, 0.0);
        EXPECT_NEAR(std::abs(w), std::max(0.0, std::abs(w0) - loss / 4), 1e-15);
    }
}

TEST(BugForces, AnUnforcedBugStopsWithinItsSpeedOverTheFrictionInSteps) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0)};
    BugWorld world = worldOf(spec);
    world.bodies[0].vx = 1.8;
    world.bodies[0].vy = -1.5;  // speed 2.343
    world.bodies[0].omega = 0.33;
    const double speed = std::hypot(1.8, -1.5);
    const int bound = static_cast<int>(std::ceil(speed / spec.physics.linearFriction));
    int stopped = -1;
    for (int step = 1; step <= bound + 5; ++step) {
        run(world, spec.params(), 1);
        const BugBody& b = world.bodies[0];
        ASSERT_GE(b.vx, 0.0);  // never reversed
        ASSERT_LE(b.vy, 0.0);
        ASSERT_GE(b.omega, 0.0);
        if (stopped < 0 && b.vx == 0.0 && b.vy == 0.0) stopped = step;
    }
    EXPECT_GT(stopped, 0);
    EXPECT_LE(stopped, bound);
    EXPECT_EQ(world.bodies[0].omega, 0.0);
    const Vec2 rest = centerOf(world.bodies[0]);
    run(world, spec.params(), 10);
    EXPECT_EQ(centerOf(world.bodies[0]), rest);
}

// [SECTION] Integration order

namespace {

// A controlled bug whose head is 2 from its target, straight ahead, with a guide that is the
// target itself (no speed limit, no lead): the lecture's spring pair, without friction.
struct SpringPair {
    BugWorldSpec spec = frictionless();
    BugWorld world;
    SpringPair() {
        spec.physics.guideSpeed = bug_limits::kGuideSpeed.hi;
        spec.physics.guideLead = bug_limits::kGuideLead.hi;
        BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
        bug.target = Vec2(3.0, 0.0);
        spec.bugs = {bug};
        world = worldOf(spec);
    }
    double stretch() const { return distance(headOf(world.bodies[0]), Vec2(3.0, 0.0)); }
    // Kinetic energy plus the spring's, while it holds.
    double energy() const {
        const BugBody& b = world.bodies[0];
        const double s = stretch();
        const double spring = s < spec.physics.attractionRadius ? 0.5 * s * s : 0.0;
        return 0.5 * b.mass * (b.vx * b.vx + b.vy * b.vy + b.omega * b.omega) + spring;
    }
};

}  // namespace

TEST(BugIntegration, VelocityThenPositionKeepsASpringPairsEnergyBoundedFor10000Steps) {
    SpringPair pair;
    const double e0 = pair.energy();  // 2: stretched by 2, at rest
    ASSERT_DOUBLE_EQ(e0, 2.0);
    double lowest = e0, highest = e0;
    for (int step = 0; step < 10000; ++step) {
        run(pair.world, pair.spec.params(), 1);
        ASSERT_LT(pair.stretch(), pair.spec.physics.attractionRadius) << "the spring broke";
        lowest = std::min(lowest, pair.energy());
        highest = std::max(highest, pair.energy());
    }
    // Semi-implicit Euler conserves a nearby energy: at omega dt = 1 the plain energy swings
    // between E0 and 2 E0, and never drifts.
    EXPECT_GE(lowest, e0 * (1 - 1e-9));
    EXPECT_LE(highest, 2.0 * e0 * (1 + 1e-9));
    // The lecture's period at unit mass and gain: 6 frames, so after 10^4 (not a multiple of 6)
    // it is still oscillating.
    EXPECT_GT(pair.world.bodies[0].vx * pair.world.bodies[0].vx, 0.0);
}

TEST(BugIntegration, PositionThenVelocityWouldGainEnergyAndBreakTheSpring) {
    SpringPair pair;
    const double e0 = pair.energy();
    StepOptions explicitEuler;
    explicitEuler.order = UpdateOrder::PositionThenVelocity;
    int broke = -1;
    for (int step = 1; step <= 20 && broke < 0; ++step) {
        run(pair.world, pair.spec.params(), 1, explicitEuler);
        if (pair.stretch() >= pair.spec.physics.attractionRadius) broke = step;
    }
    // The amplitude grows by sqrt(2) a step, so the spring breaks within a few steps and the bug
    // flies off with more than twice the energy it had.
    ASSERT_GT(broke, 0);
    EXPECT_LE(broke, 5);
    run(pair.world, pair.spec.params(), 100, explicitEuler);
    EXPECT_GE(pair.energy(), 2.0 * e0);
    EXPECT_GT(pair.stretch(), 100.0);
}

// [SECTION] Soft overlap

namespace {

// The closest two unit-mass bugs come when they meet head-on at closing speed u, starting
// 20 + offset apart.
double closestApproach(double u, double dt, double offset) {
    BugWorldSpec spec = frictionless();
    spec.dt = dt;
    spec.bugs = {bugAt(Behavior::Idle, -10 - offset, 0), bugAt(Behavior::Idle, 10, 0, kPi)};
    BugWorld world = worldOf(spec);
    world.bodies[0].vx = u / 2;
    world.bodies[1].vx = -u / 2;
    double closest = 1e9;
    for (int step = 0; step < static_cast<int>(40 / dt); ++step) {
        run(world, spec.params(), 1);
        closest = std::min(closest, world.bodies[1].x - world.bodies[0].x);
    }
    return closest;
}

}  // namespace

TEST(BugOverlap, ClosestBugApproachStaysAboveTheSoftOverlapBound) {
    // Energy: (d - r)^2 / 2 = m_reduced u^2 / 2, so r = d - u sqrt(m_reduced / gain); a step of
    // dt can overshoot that by at most half a step's travel.
    const double d = 5.0, reduced = 0.5;
    for (const double u : {1.0, 1.5, 3.0}) {
        const double bound = d - u * std::sqrt(reduced);
        for (const double dt : {1.0, 0.5, 0.25}) {
            for (int k = 0; k < 10; ++k) {
                const double r = closestApproach(u, dt, 0.3 * k);
                EXPECT_GE(r, bound - u * dt / 2) << "u " << u << " dt " << dt << " offset " << k;
                EXPECT_LT(r, d);  // soft: they do come within the repulsion radius
            }
        }
    }
    // At 3 units a frame the bugs overlap the radius 5 down to about 2.9, as the reference says,
    // and the small-step limit is the continuous bound.
    EXPECT_NEAR(closestApproach(3.0, 0.05, 0.0), d - 3.0 * std::sqrt(reduced), 0.005);
}

TEST(BugOverlap, ClosestTreeApproachStaysAboveTheSoftOverlapBound) {
    // A static tree of radius 2: r = d + radius - u sqrt(m / gain).
    for (const double u : {0.5, 1.0, 2.0}) {
        BugWorldSpec spec = frictionless();
        spec.dt = 0.25;
        spec.trees = {Tree{Vec2(20.0, 0.0), 2.0}};
        spec.bugs = {bugAt(Behavior::Idle, 0, 0)};
        BugWorld world = worldOf(spec);
        world.bodies[0].vx = u;
        double closest = 1e9;
        for (int step = 0; step < 400; ++step) {
            run(world, spec.params(), 1);
            closest = std::min(closest, 20.0 - world.bodies[0].x);
        }
        const double bound = 5.0 + 2.0 - u;
        EXPECT_GE(closest, bound - u * spec.dt / 2) << u;
        EXPECT_LT(closest, 7.0);
        EXPECT_LT(world.bodies[0].vx, 0.0);  // bounced back
    }
}

// [SECTION] Behaviours

TEST(BugBehaviors, ASubmissiveFollowerSettlesBehindItsLeadersTail) {
    BugWorldSpec spec;
    // A leader too heavy to be pushed (its friction holds it), and a follower behind, to its left.
    spec.bugs = {bugAt(Behavior::Idle, 0, 0, 0.0, 1000.0),
                 bugAt(Behavior::Submissive, -8, 1.5, 0.3)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 600);
    const BugBody& leader = world.bodies[0];
    const BugBody& follower = world.bodies[1];
    // Balance of spring and repulsion on the line: gain_A (D - 2) = gain_R (5 - D), D = 3.5,
    // within the friction's dead band (0.1 of force on a unit mass).
    EXPECT_NEAR(distance(centerOf(follower), centerOf(leader)), 3.5, 0.06);
    EXPECT_LT(follower.x, leader.x - 3.0);  // behind
    EXPECT_NEAR(distance(headOf(follower), tailOf(leader)), 1.5, 0.06);
    // Facing the leader's tail.
    const Vec2 tail = tailOf(leader), head = headOf(follower);
    const double toTail = std::atan2(tail.y - follower.y, tail.x - follower.x);
    EXPECT_NEAR(std::remainder(follower.heading - toTail, 2 * kPi), 0.0, 0.05);
    (void)head;
    EXPECT_EQ(follower.vx, 0.0);  // settled
    EXPECT_EQ(follower.vy, 0.0);
}

TEST(BugBehaviors, ASubmissiveBugFollowsOnlyABugAheadOfIt) {
    BugWorldSpec spec;
    // The only other bug is behind it: it has no one to follow and stays where it is.
    spec.bugs = {bugAt(Behavior::Submissive, 0, 0, 0.0), bugAt(Behavior::Idle, -7, 0)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 100);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));
}

TEST(BugBehaviors, AnAggressiveBugReachesItsTargetsHead) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Idle, 0, 0, 0.0, 1000.0),
                 bugAt(Behavior::Aggressive, -6, -4, 0.5)};
    BugWorld world = worldOf(spec);
    double closest = 1e9;
    int reachedAt = -1;
    for (int step = 1; step <= 600; ++step) {
        run(world, spec.params(), 1);
        const double d = distance(headOf(world.bodies[1]), headOf(world.bodies[0]));
        closest = std::min(closest, d);
        if (reachedAt < 0 && d < 1.6) reachedAt = step;
    }
    // Head to head, spring against repulsion: the heads settle 1.5 apart, the centres 3.5.
    ASSERT_GT(reachedAt, 0);
    EXPECT_LT(reachedAt, 300);
    EXPECT_NEAR(distance(headOf(world.bodies[1]), headOf(world.bodies[0])), 1.5, 0.06);
    EXPECT_GT(closest, 1.0);  // soft repulsion keeps the bodies apart
}

TEST(BugBehaviors, AControlledBugVisitsItsWaypointsInTurn) {
    BugWorldSpec spec;
    BugSpec bug = bugAt(Behavior::Controlled, 0, 0);
    bug.waypoints = {Vec2(12, 0), Vec2(12, 12), Vec2(0, 12)};
    spec.bugs = {bug};
    BugWorld world = worldOf(spec);
    std::vector<std::uint32_t> visited;
    std::uint32_t current = world.steering[0].waypointIndex;
    for (int step = 0; step < 2000; ++step) {
        run(world, spec.params(), 1);
        const std::uint32_t now = world.steering[0].waypointIndex;
        if (now != current) {
            // It moves on only once its head has come within reach of the waypoint it leaves.
            EXPECT_LE(distance(headOf(world.bodies[0]), bug.waypoints[current]),
                      spec.physics.waypointReach);
            visited.push_back(now);
            current = now;
        }
    }
    ASSERT_GE(visited.size(), 4u);
    for (std::size_t i = 0; i < visited.size(); ++i)
        EXPECT_EQ(visited[i], (i + 1) % 3);
    // The guide walks at guide_speed: the bug cruises at about that speed, never much faster.
    double fastest = 0.0;
    for (int step = 0; step < 500; ++step) {
        run(world, spec.params(), 1);
        fastest = std::max(fastest, std::hypot(world.bodies[0].vx, world.bodies[0].vy));
    }
    EXPECT_GT(fastest, 0.5 * spec.physics.guideSpeed);
    EXPECT_LT(fastest, 3.0 * spec.physics.guideSpeed);
}

TEST(BugBehaviors, AControlledBugWithoutATargetFeelsNoAttraction) {
    BugWorldSpec spec;
    spec.bugs = {bugAt(Behavior::Controlled, 0, 0), bugAt(Behavior::Idle, 30, 0)};
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 50);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));
    // The editor's mouse: a target set later pulls it; clearing it lets it coast to a stop.
    setTarget(world, 0, Vec2(0.0, 10.0));
    run(world, spec.params(), 200);
    EXPECT_LT(distance(headOf(world.bodies[0]), Vec2(0.0, 10.0)), 0.5);
    setTarget(world, 0, std::nullopt);
    run(world, spec.params(), 100);
    EXPECT_EQ(world.bodies[0].vx, 0.0);
    EXPECT_EQ(world.bodies[0].vy, 0.0);
}

// [SECTION] Ring and match

namespace {

// Two sumo bugs facing each other in a ring of radius 12.
BugWorldSpec sumoPair(double heavy, double light, double dt = 1.0) {
    BugWorldSpec spec;
    spec.dt = dt;
    spec.ring = Ring{Vec2(0.0, 0.0), 12.0};
    spec.bugs = {bugAt(Behavior::Sumo, -4, 0, 0.0, heavy), bugAt(Behavior::Sumo, 4, 0, kPi, light)};
    return spec;
}

}  // namespace

TEST(BugRing, AHeavierSumoBugPushesALighterOneOutOfTheRing) {
    const BugWorldSpec spec = sumoPair(2.0, 1.0);
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 300);
    EXPECT_EQ(world.outStep[0], -1);
    ASSERT_GT(world.outStep[1], 0);
    EXPECT_LT(world.outStep[1], 100);
    // Marked at the step its centre left the ring, and never again.
    const std::int64_t out = world.outStep[1];
    run(world, spec.params(), 50);
    EXPECT_EQ(world.outStep[1], out);
}

TEST(BugRing, EqualSumoBugsPushToAStandstill) {
    // A sumo bug pulls with mass x sumo_pull: equal masses, equal pulls, nobody wins.
    const BugWorldSpec spec = sumoPair(1.5, 1.5);
    BugWorld world = worldOf(spec);
    run(world, spec.params(), 1000);
    EXPECT_EQ(world.outStep[0], -1);
    EXPECT_EQ(world.outStep[1], -1);
    EXPECT_NEAR(world.bodies[0].x, -world.bodies[1].x, 1e-9);
}

TEST(BugRing, TheMatchEndsWhenOneSideHasNoBugLeftInTheRing) {
    // Several heavy sumo bugs against the user's light bug, which does not fight back.
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Idle, 0, 0), bugAt(Behavior::Sumo, -5, 1, 0.0, 3.0),
                 bugAt(Behavior::Sumo, 5, -1, kPi, 3.0),
                 bugAt(Behavior::Sumo, 0, 6, -kPi / 2, 3.0)};
    BugWorld world = worldOf(spec);
    EXPECT_EQ(world.match.winner, MatchWinner::None);
    for (int step = 0; step < 2000 && world.match.winner == MatchWinner::None; ++step)
        run(world, spec.params(), 1);
    ASSERT_EQ(world.match.winner, MatchWinner::Sumo);
    EXPECT_EQ(world.match.endStep, world.outStep[0]);
    // Over is over.
    run(world, spec.params(), 100);
    EXPECT_EQ(world.match.winner, MatchWinner::Sumo);
}

TEST(BugRing, BugsOutsideTheRingAtTheStartAreOutAtStepZero) {
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Controlled, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    BugWorld userWins = worldOf(spec);
    EXPECT_EQ(userWins.outStep[1], 0);
    EXPECT_EQ(userWins.match.winner, MatchWinner::User);
    EXPECT_EQ(userWins.match.endStep, 0);

    spec.bugs[0].position = Vec2(0, 10.5);
    spec.bugs[1].position = Vec2(0, 0);
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::Sumo);
    spec.bugs[1].position = Vec2(-11, 0);
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::Draw);
    // No match without both sides, or without a ring.
    spec.bugs = {bugAt(Behavior::Sumo, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    EXPECT_EQ(worldOf(spec).match.winner, MatchWinner::None);
    spec.ring.reset();
    spec.bugs = {bugAt(Behavior::Idle, 0, 0), bugAt(Behavior::Sumo, 20, 0)};
    BugWorld noRing = worldOf(spec);
    EXPECT_EQ(noRing.match.winner, MatchWinner::None);
    EXPECT_EQ(noRing.outStep[1], -1);
}

TEST(BugRing, ASumoBugIgnoresBugsThatAreOutAndStopsPullingOnceOut) {
    BugWorldSpec spec;
    spec.ring = Ring{Vec2(0.0, 0.0), 10.0};
    spec.bugs = {bugAt(Behavior::Sumo, 0, 0), bugAt(Behavior::Idle, 14, 0)};
    BugWorld world = worldOf(spec);
    ASSERT_EQ(world.outStep[1], 0);
    run(world, spec.params(), 100);
    EXPECT_EQ(centerOf(world.bodies[0]), Vec2(0.0, 0.0));  // nobody left to fight
}

// [SECTION] Time step and robustness

TEST(BugTimeStep, HalvingTheTimeStepGivesTheSameSumoWinnerAtAboutTheSameTime) {
    double outTime[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
        const double dt = k == 0 ? 1.0 : 0.5;
        const BugWorldSpec spec = sumoPair(2.0, 1.0, dt);
        BugWorld world = worldOf(spec);
        run(world, spec.params(), static_cast<int>(300 / dt));
        EXPECT_EQ(world.outStep[0], -1) << dt;
        ASSERT_GT(world.outStep[1], 0) << dt;
        outTime[k] = static_cast<double>(world.outStep[1]) * dt;  // in frames
    }
    EXPECT_NEAR(outTime[1], outTime[0], 0.15 * outTime[0]);
}

TEST(BugTimeStep, HundredThousandStepsWithRandomValidParametersStayFinite) {
    // 20 small worlds, each with its own parameters drawn across their valid ranges (log-uniform
    // for the positive ones, so both ends are visited), 5,000 steps each.
    Random rng(2024);
    const auto logUniform = [&](ValueRange r) {
        const double lo = std::max(r.lo, 1e-3);
        return std::exp(rng.uniform(std::log(lo), std::log(r.hi)));
    };
    for (int world = 0; world < 20; ++world) {
        BugWorldSpec spec;
        for (const auto& field : kPhysicsFields)
            spec.physics.*field.member =
                rng.uniform(0, 1) < 0.1 ? field.range.lo : logUniform(field.range);
        for (const auto& field : kGaitFields)
            spec.gait.*field.member = logUniform(field.range);
        spec.gait.legs = 1 + static_cast<int>(rng.uniform(0, 1) * bug_limits::kMaxLegs);
        spec.gait.mapping = kSwingMappings[world % 3];
        spec.gait.coordination = kLegCoordinations[(world / 3) % 3];
        spec.dt = logUniform(bug_limits::kDt);
        spec.ring = Ring{Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), logUniform({1, 100})};
        spec.trees = {Tree{Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10)), rng.uniform(0, 3)}};
        for (int i = 0; i < 4; ++i) {
            BugSpec bug = bugAt(kBehaviors[(world + i) % 5], rng.uniform(-8, 8), rng.uniform(-8, 8),
                                rng.uniform(-kPi, kPi));
            // Any mass the head's spring is stable at.
            const double lightest = spec.dt * spec.dt * spec.physics.attractionGain / 2;
            bug.mass = std::max(lightest * 1.01, logUniform(bug_limits::kMass));
            if (bug.mass > bug_limits::kMass.hi) bug.mass = bug_limits::kMass.hi;
            bug.waypoints = {Vec2(rng.uniform(-20, 20), rng.uniform(-20, 20)),
                             Vec2(rng.uniform(-20, 20), rng.uniform(-20, 20))};
            spec.bugs.push_back(bug);
        }
        BugWorld w = worldOf(spec);
        for (int chunk = 0; chunk < 50; ++chunk) {
            run(w, spec.params(), 100);
            ASSERT_TRUE(allFinite(w)) << "world " << world << " step " << w.step;
        }
        EXPECT_EQ(w.step, 5000);
    }
}
