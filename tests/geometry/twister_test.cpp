// Twister (geometry/twister.h): the falloff and the weights against their formulas, the warp
// against an independent exponential (Taylor series) of the blended twist, the paper's
// constraints at the grab points (position exactly, Jacobian by finite differences), points
// beyond every radius left alone, independence of the world frame, mirror symmetry, the parallel
// apply, and validation.
// [SECTION] Falloff and weights
// [SECTION] The warp
// [SECTION] Grab points
// [SECTION] Symmetries
// [SECTION] apply over spans
// [SECTION] Validation
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/twister.h"
#include "support/alloc_counter.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

namespace {

// Handles grabbed at random poses within extent of the origin, moved by random motions of up
// to angle radians and offset units, with radii from 1.5 to 4.
std::vector<TwisterHandle> randomHandles(Random& random, int count, double extent = 1.5,
                                         double angle = 1.5, double offset = 1.0) {
    std::vector<TwisterHandle> handles;
    for (int h = 0; h < count; ++h) {
        TwisterHandle handle;
        handle.grab = random.pose(extent);
        const Pose move = Pose::fromPositionRotation(
            random.vec(-offset, offset), axisAngle(random.unitVec(), random.uniform(0, angle)));
        handle.current = move * handle.grab;
        handle.radius = random.uniform(1.5, 4.0);
        handles.push_back(handle);
    }
    return handles;
}

TwisterWarp warpOf(const std::vector<TwisterHandle>& handles) {
    TwisterWarp warp;
    EXPECT_FALSE(warp.assign(handles).has_value());
    return warp;
}

double phiFormula(double x) {
    return x < 1.0 ? std::pow(1.0 - x * x, 3) : 0.0;
}

// The weights as the issue writes them: phi(d_h / r_h) prod_{k != h} d_k^2 / sum_j
// prod_{k != j} d_k^2, with plain products (no rescaling).
std::vector<double> productRuleWeights(const std::vector<TwisterHandle>& handles, const Vec3& p) {
    const std::size_t n = handles.size();
    std::vector<double> d(n), w(n);
    for (std::size_t h = 0; h < n; ++h)
        d[h] = glm::length(p - handles[h].grab.O);
    const auto productExcept = [&](std::size_t skip) {
        double product = 1.0;
        for (std::size_t k = 0; k < n; ++k)
            if (k != skip) product *= d[k] * d[k];
        return product;
    };
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j)
        sum += productExcept(j);
    for (std::size_t h = 0; h < n; ++h)
        w[h] = phiFormula(d[h] / handles[h].radius) * productExcept(h) / sum;
    return w;
}

// The rotation part of a pose as its three columns.
std::array<Vec3, 3> columns(const Pose& pose) {
    return {pose.I, pose.J, pose.K};
}

// Reflection through the plane x = 0, applied to points and (as M P M) to poses: the mirrored
// pose is again a rotation (det (M R M) = det R).
Vec3 mirror(const Vec3& p) {
    return Vec3(-p.x, p.y, p.z);
}
Pose mirror(const Pose& pose) {
    Pose m;
    m.O = mirror(pose.O);
    m.I = -mirror(pose.I);
    m.J = mirror(pose.J);
    m.K = mirror(pose.K);
    return m;
}

}  // namespace

// [SECTION] Falloff and weights

TEST(TwisterFalloff, IsOneMinusXSquaredCubedBelowOneAndZeroBeyond) {
    EXPECT_EQ(twisterFalloff(0.0), 1.0);
    EXPECT_DOUBLE_EQ(twisterFalloff(0.5), 0.421875);  // (3/4)^3
    EXPECT_NEAR(twisterFalloff(0.9), std::pow(0.19, 3), 1e-16);
    EXPECT_EQ(twisterFalloff(1.0), 0.0);
    EXPECT_EQ(twisterFalloff(2.0), 0.0);
    EXPECT_EQ(twisterFalloff(std::numeric_limits<double>::quiet_NaN()), 0.0);
    EXPECT_EQ(twisterFalloff(std::numeric_limits<double>::infinity()), 0.0);
}

TEST(TwisterFalloff, VanishesToThirdOrderAtOneSoTheWarpHasNoCreaseAtTheRadius) {
    // phi(1 - h) = (2h - h^2)^3 ~ 8 h^3: phi, phi' and phi'' are all 0 at 1.
    for (double h : {1e-2, 1e-3, 1e-4})
        EXPECT_NEAR(twisterFalloff(1.0 - h) / (h * h * h), 8.0 * std::pow(1.0 - h / 2.0, 3), 1e-6)
            << h;
    // And flat at 0: phi(h) = 1 - 3 h^2 + O(h^4), no linear term.
    for (double h : {1e-2, 1e-3})
        EXPECT_NEAR((1.0 - twisterFalloff(h)) / (h * h), 3.0, 4.0 * h * h) << h;
}

TEST(TwisterWeights, OneHandleIsTheFalloffOfTheDistanceOverTheRadius) {
    TwisterHandle handle{Pose::fromPositionRotation(Vec3(1, 2, 3), Quat(1, 0, 0, 0)), Pose{}, 2.0};
    const TwisterWarp warp = warpOf({handle});
    Random random(11);
    for (int i = 0; i < 200; ++i) {
        const Vec3 p = Vec3(1, 2, 3) + random.vec(-2, 2);
        std::array<double, 1> w{};
        warp.weights(p, w);
        EXPECT_NEAR(w[0], phiFormula(glm::length(p - Vec3(1, 2, 3)) / 2.0), 1e-15);
    }
}

TEST(TwisterWeights, TwoHandlesFollowTheIssuesFormula) {
    Random random(12);
    for (int trial = 0; trial < 20; ++trial) {
        const std::vector<TwisterHandle> handles = randomHandles(random, 2);
        const TwisterWarp warp = warpOf(handles);
        for (int i = 0; i < 50; ++i) {
            const Vec3 p = random.vec(-3, 3);
            const double d1 = glm::length(p - handles[0].grab.O);
            const double d2 = glm::length(p - handles[1].grab.O);
            const double w1 = phiFormula(d1 / handles[0].radius) * d2 * d2 / (d1 * d1 + d2 * d2);
            const double w2 = phiFormula(d2 / handles[1].radius) * d1 * d1 / (d1 * d1 + d2 * d2);
            std::array<double, 2> w{};
            warp.weights(p, w);
            EXPECT_NEAR(w[0], w1, 1e-14);
            EXPECT_NEAR(w[1], w2, 1e-14);
            EXPECT_LE(w[0] + w[1], 1.0 + 1e-15);
        }
    }
}

TEST(TwisterWeights, ManyHandlesFollowTheProductRule) {
    Random random(13);
    for (int n = 3; n <= kMaxTwisterHandles; ++n) {
        const std::vector<TwisterHandle> handles = randomHandles(random, n);
        const TwisterWarp warp = warpOf(handles);
        for (int i = 0; i < 50; ++i) {
            const Vec3 p = random.vec(-3, 3);
            const std::vector<double> expected = productRuleWeights(handles, p);
            std::array<double, kMaxTwisterHandles> w{};
            warp.weights(p, w);
            double sum = 0.0;
            for (int h = 0; h < n; ++h) {
                EXPECT_NEAR(w[h], expected[h], 1e-14) << "n " << n << " handle " << h;
                EXPECT_GE(w[h], 0.0);
                sum += w[h];
            }
            EXPECT_LE(sum, 1.0 + 1e-15);
        }
    }
}

TEST(TwisterWeights, AreOneAtTheirOwnGrabPointAndZeroAtTheOthers) {
    Random random(14);
    const std::vector<TwisterHandle> handles = randomHandles(random, 4);
    const TwisterWarp warp = warpOf(handles);
    for (int h = 0; h < 4; ++h) {
        std::array<double, 4> w{};
        warp.weights(handles[h].grab.O, w);
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(w[k], k == h ? 1.0 : 0.0) << "at handle " << h << ", weight " << k;
    }
}

TEST(TwisterWeights, HandlesGrabbedAtOnePointShareItsWeight) {
    TwisterHandle a{Pose{}, Pose::fromPositionRotation(Vec3(1, 0, 0), Quat(1, 0, 0, 0)), 1.0};
    TwisterHandle b = a;
    b.current.O = Vec3(0, 1, 0);
    const TwisterWarp warp = warpOf({a, b});
    std::array<double, 2> w{};
    warp.weights(Vec3(0.0), w);
    EXPECT_EQ(w[0], 0.5);
    EXPECT_EQ(w[1], 0.5);
    const Vec3 moved = warp.apply(Vec3(0.0));
    EXPECT_NEAR(moved.x, 0.5, 1e-15);
    EXPECT_NEAR(moved.y, 0.5, 1e-15);
}

// [SECTION] The warp

TEST(TwisterWarp, EachTwistExponentiatesToItsHandlesMotion) {
    Random random(21);
    const std::vector<TwisterHandle> handles = randomHandles(random, 8, 3.0, 3.0, 2.0);
    const TwisterWarp warp = warpOf(handles);
    ASSERT_EQ(warp.twists().size(), 8u);
    for (int h = 0; h < 8; ++h) {
        const TwisterWarp::Twist& xi = warp.twists()[h];
        const Pose moved = expSeries(xi.omega, xi.v) * handles[h].grab;
        EXPECT_LT(poseDistance(moved, handles[h].current), 1e-12) << "handle " << h;
    }
}

TEST(TwisterWarp, MovesEachPointByTheExponentialOfTheBlendedTwist) {
    Random random(22);
    for (int n = 1; n <= 3; ++n) {
        const std::vector<TwisterHandle> handles = randomHandles(random, n);
        const TwisterWarp warp = warpOf(handles);
        for (int i = 0; i < 100; ++i) {
            const Vec3 p = random.vec(-3, 3);
            const std::vector<double> w = productRuleWeights(handles, p);
            Vec3 omega(0.0), v(0.0);
            for (int h = 0; h < n; ++h) {
                omega += w[h] * warp.twists()[h].omega;
                v += w[h] * warp.twists()[h].v;
            }
            const Vec3 expected = expSeries(omega, v).transformPoint(p);
            EXPECT_LT(glm::length(warp.apply(p) - expected), 1e-12) << "n " << n;
        }
    }
}

TEST(TwisterWarp, LeavesPointsBeyondEveryRadiusBitForBit) {
    Random random(23);
    const std::vector<TwisterHandle> handles = randomHandles(random, 2);
    const TwisterWarp warp = warpOf(handles);
    int tested = 0;
    while (tested < 500) {
        const Vec3 p = random.vec(-12, 12);
        bool outside = true;
        for (const TwisterHandle& h : handles)
            outside = outside && glm::length(p - h.grab.O) >= h.radius;
        if (!outside) continue;
        const Vec3 moved = warp.apply(p);
        EXPECT_EQ(moved.x, p.x);
        EXPECT_EQ(moved.y, p.y);
        EXPECT_EQ(moved.z, p.z);
        ++tested;
    }
    // Exactly on a radius the falloff is 0 too.
    const Vec3 onRadius = handles[0].grab.O + Vec3(handles[0].radius, 0, 0);
    if (glm::length(onRadius - handles[1].grab.O) >= handles[1].radius) {
        EXPECT_EQ(warp.apply(onRadius), onRadius);
    }
}

TEST(TwisterWarp, AHandleThatHasNotMovedIsTheIdentity) {
    // Grabbed at a pose with an exact inverse: the twist is exactly zero, so is the motion.
    TwisterHandle still{Pose::fromPositionRotation(Vec3(0.5, -1, 2), Quat(1, 0, 0, 0)), Pose{},
                        3.0};
    still.current = still.grab;
    TwisterWarp warp = warpOf({still});
    Random random(24);
    for (int i = 0; i < 100; ++i) {
        const Vec3 p = random.vec(-2, 2);
        EXPECT_EQ(warp.apply(p), p);
    }
    // Grabbed at any pose: the identity to rounding.
    for (int trial = 0; trial < 20; ++trial) {
        still.grab = random.pose(2.0);
        still.current = still.grab;
        warp = warpOf({still});
        for (int i = 0; i < 20; ++i) {
            const Vec3 p = random.vec(-2, 2);
            EXPECT_LT(glm::length(warp.apply(p) - p), 1e-14);
        }
    }
}

TEST(TwisterWarp, WithNoHandlesIsTheIdentity) {
    TwisterWarp warp;
    EXPECT_EQ(warp.handleCount(), 0);
    EXPECT_EQ(warp.apply(Vec3(1, 2, 3)), Vec3(1, 2, 3));
}

// [SECTION] Grab points

TEST(TwisterWarp, MovesEachGrabPointExactlyToItsHandlesPosition) {
    Random random(31);
    for (int n = 1; n <= kMaxTwisterHandles; ++n) {
        for (int trial = 0; trial < 10; ++trial) {
            const std::vector<TwisterHandle> handles = randomHandles(random, n, 2.0, 3.0, 2.0);
            const TwisterWarp warp = warpOf(handles);
            for (int h = 0; h < n; ++h)
                EXPECT_LT(glm::length(warp.apply(handles[h].grab.O) - handles[h].current.O), 1e-12)
                    << "n " << n << " handle " << h;
        }
    }
}

TEST(TwisterWarp, JacobianAtAGrabPointIsTheHandlesRotation) {
    Random random(32);
    const double step = 1e-5;
    for (int n = 1; n <= 3; ++n) {
        for (int trial = 0; trial < 10; ++trial) {
            const std::vector<TwisterHandle> handles = randomHandles(random, n);
            const TwisterWarp warp = warpOf(handles);
            for (int h = 0; h < n; ++h) {
                const Vec3 c = handles[h].grab.O;
                // The rotation of H G^-1, column by column.
                const Pose d = handles[h].current * handles[h].grab.inverse();
                const std::array<Vec3, 3> expected = columns(d);
                for (int axis = 0; axis < 3; ++axis) {
                    Vec3 e(0.0);
                    e[axis] = step;
                    const Vec3 column = (warp.apply(c + e) - warp.apply(c - e)) / (2.0 * step);
                    EXPECT_LT(glm::length(column - expected[axis]), 1e-6)
                        << "n " << n << " handle " << h << " column " << axis;
                }
            }
        }
    }
}

// [SECTION] Symmetries

TEST(TwisterWarp, DoesNotDependOnTheWorldFrame) {
    Random random(41);
    for (int n = 1; n <= 3; ++n) {
        for (int trial = 0; trial < 10; ++trial) {
            const std::vector<TwisterHandle> handles = randomHandles(random, n);
            const Pose c = random.pose(3.0);
            std::vector<TwisterHandle> conjugated = handles;
            for (TwisterHandle& h : conjugated) {
                h.grab = c * h.grab;
                h.current = c * h.current;
            }
            const TwisterWarp warp = warpOf(handles);
            const TwisterWarp other = warpOf(conjugated);
            for (int i = 0; i < 50; ++i) {
                const Vec3 p = random.vec(-3, 3);
                const Vec3 expected = c.transformPoint(warp.apply(p));
                EXPECT_LT(glm::length(other.apply(c.transformPoint(p)) - expected), 1e-12);
            }
        }
    }
}

TEST(TwisterWarp, MirroredHandlesGiveAMirroredResult) {
    Random random(42);
    for (int trial = 0; trial < 20; ++trial) {
        // One handle on the -x side, the other its mirror image through x = 0, moved in mirror
        // fashion (the mirrored motion M D M).
        TwisterHandle left = randomHandles(random, 1)[0];
        left.grab.O.x = -std::abs(left.grab.O.x) - 0.5;
        left.current =
            Pose::fromPositionRotation(random.vec(-1, 1), axisAngle(random.unitVec(), 1.2)) *
            left.grab;
        const TwisterHandle right{mirror(left.grab), mirror(left.current), left.radius};
        ASSERT_TRUE(right.grab.isValid());
        const TwisterWarp warp = warpOf({left, right});
        for (int i = 0; i < 50; ++i) {
            const Vec3 p = random.vec(-3, 3);
            EXPECT_LT(glm::length(warp.apply(mirror(p)) - mirror(warp.apply(p))), 1e-12);
        }
        // Points on the plane of symmetry stay on it.
        const Vec3 onPlane(0.0, random.uniform(-1, 1), random.uniform(-1, 1));
        EXPECT_LT(std::abs(warp.apply(onPlane).x), 1e-12);
    }
}

// [SECTION] apply over spans

TEST(TwisterWarp, ApplyOverASpanIsApplyPerPointOnOneOrTwoThreads) {
    Random random(51);
    const std::vector<TwisterHandle> handles = randomHandles(random, 2);
    TwisterWarp warp = warpOf(handles);
    std::vector<Vec3> in(20000);
    for (Vec3& p : in)
        p = random.vec(-4, 4);
    std::vector<Vec3> expected(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
        expected[i] = warp.apply(in[i]);
    for (int threads : {1, 2}) {
        warp.setThreadCount(threads);
        EXPECT_EQ(warp.threadCount(), threads);
        std::vector<Vec3> out(in.size());
        warp.apply(in, out);  // warm-up: OpenMP starts its threads
        std::fill(out.begin(), out.end(), Vec3(0.0));
        {
            // The counter sees the calling thread's allocations (with 2 threads, its half).
            const AllocationScope scope;
            warp.apply(in, out);
            EXPECT_EQ(scope.count(), 0u) << threads << " threads";
        }
        for (std::size_t i = 0; i < in.size(); ++i)
            ASSERT_EQ(out[i], expected[i]) << "point " << i << ", " << threads << " threads";
        // In place.
        std::vector<Vec3> inPlace = in;
        warp.apply(inPlace, inPlace);
        EXPECT_EQ(inPlace, expected);
    }
}

TEST(TwisterWarp, AssignAllocatesNothingOnceItHasRoom) {
    Random random(52);
    const std::vector<TwisterHandle> handles = randomHandles(random, 2);
    TwisterWarp warp = warpOf(handles);
    const AllocationScope scope;
    for (int i = 0; i < 10; ++i)
        EXPECT_FALSE(warp.assign(handles).has_value());
    EXPECT_EQ(scope.count(), 0u);
}

// [SECTION] Validation

TEST(TwisterWarp, RefusesBadHandlesAndKeepsTheIdentity) {
    Random random(61);
    std::vector<TwisterHandle> handles = randomHandles(random, 2);
    TwisterWarp warp = warpOf(handles);
    const Vec3 p = handles[0].grab.O;

    handles[1].radius = 0.0;
    std::optional<FieldError> error = warp.assign(handles);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->field, "handles[1].radius");
    EXPECT_EQ(warp.handleCount(), 0);
    EXPECT_EQ(warp.apply(p), p);

    handles[1].radius = std::numeric_limits<double>::infinity();
    EXPECT_EQ(warp.assign(handles)->field, "handles[1].radius");
    handles[1].radius = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(warp.assign(handles)->field, "handles[1].radius");
    handles[1].radius = 1.0;

    handles[0].grab.I = Vec3(2, 0, 0);
    EXPECT_EQ(warp.assign(handles)->field, "handles[0].grab");
    handles[0].grab = Pose{};
    handles[0].current.O.y = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(warp.assign(handles)->field, "handles[0].pose");
    handles[0].current = Pose{};

    handles.resize(kMaxTwisterHandles + 1, handles[0]);
    error = warp.assign(handles);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->field, "handles");
    EXPECT_EQ(error->message, "expected at most 8 handles, found 9");
}

TEST(TwisterSpecValidate, NamesTheField) {
    TwisterSpec spec;
    spec.handles.resize(2);
    EXPECT_FALSE(validate(spec).has_value());

    spec.mesh.radius = -1.0;
    EXPECT_EQ(validate(spec)->field, "mesh.radius");
    spec.mesh.radius = 1.0;

    spec.handles[1].radius = 0.0;
    EXPECT_EQ(validate(spec)->field, "handles[1].radius");
    spec.handles[1].radius = 1e7;
    EXPECT_EQ(validate(spec)->field, "handles[1].radius");
    spec.handles[1].radius = 1.0;

    spec.handles[0].grabRotation = Quat(0, 0, 0, 0);
    EXPECT_EQ(validate(spec)->field, "handles[0].grab.rotation");
    spec.handles[0].grabRotation = Quat(1, 0, 0, 0);
    spec.handles[0].position.z = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(validate(spec)->field, "handles[0].pose.position[2]");
    spec.handles[0].position.z = 0.0;
    spec.handles[0].rotation = Quat(2, 0, 0, 0);
    EXPECT_EQ(validate(spec)->field, "handles[0].pose.rotation");
    spec.handles[0].rotation = Quat(1, 0, 0, 0);

    spec.handles.resize(9);
    EXPECT_EQ(validate(spec)->field, "handles");
}

TEST(TwisterSpec, HandlesBecomeTheWarpsHandles) {
    TwisterSpec spec;
    TwisterHandleSpec h;
    h.grabPosition = Vec3(1, 2, 3);
    h.position = Vec3(0, 1, 0);
    h.rotation = axisAngle(Vec3(0, 0, 1), 0.5);
    h.radius = 2.5;
    spec.handles = {h};
    const std::vector<TwisterHandle> handles = twisterHandles(spec);
    ASSERT_EQ(handles.size(), 1u);
    EXPECT_EQ(handles[0].grab.O, Vec3(1, 2, 3));
    EXPECT_EQ(handles[0].current.O, Vec3(0, 1, 0));
    EXPECT_LT(quatDistance(handles[0].current.rotation(), h.rotation), 1e-15);
    EXPECT_EQ(handles[0].radius, 2.5);
}

TEST(TwisterSpec, AHandleRoundTripsThroughItsSpec) {
    Random random(71);
    for (const TwisterHandle& handle : randomHandles(random, 20)) {
        const TwisterHandleSpec spec = TwisterHandleSpec::fromHandle(handle);
        EXPECT_EQ(spec.grabPosition, handle.grab.O);
        EXPECT_EQ(spec.position, handle.current.O);
        EXPECT_EQ(spec.radius, handle.radius);
        EXPECT_GE(spec.rotation.w, 0.0);
        const TwisterHandle back = spec.handle();
        EXPECT_LT(poseDistance(back.grab, handle.grab), 1e-14);
        EXPECT_LT(poseDistance(back.current, handle.current), 1e-14);
    }
}
