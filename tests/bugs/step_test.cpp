// The step as an integrator: the update order, soft overlap between bugs and with trees, and the
// time step (the same match at half the step; random valid parameters stay finite).
// [SECTION] Integration order
// [SECTION] Soft overlap
// [SECTION] Time step and robustness
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bugs/step.h"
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
