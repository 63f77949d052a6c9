// The time -> u map (motion/timing.cpp): without times exactly u = t / duration; with times a
// monotone, C1 cubic through every key, checked against an independent computation of the
// Fritsch-Butland tangents and the Hermite form, on dense samplings.
// [SECTION] Without times
// [SECTION] With times
// [SECTION] From a spec
// [SECTION] Speeds over time
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "motion/analysis.h"
#include "motion/motion.h"
#include "motion/spec.h"
#include "motion/timing.h"
#include "support/alloc_counter.h"

using namespace motionlab;

namespace {

// The map's knots as a test computes them: times, then u = j/m.
struct Knots {
    std::vector<double> t, u;
};

Knots knotsOf(const std::vector<double>& times, bool closed) {
    const int n = static_cast<int>(times.size());
    const int m = closed ? n : n - 1;
    Knots k;
    k.t = times;
    if (closed) k.t.push_back(times.back() + (times.back() - times.front()) / (n - 1));
    for (int j = 0; j <= m; ++j)
        k.u.push_back(static_cast<double>(j) / m);
    return k;
}

// Independent: the tangents from their definition, then the Hermite basis functions.
double referenceParameter(const Knots& k, bool closed, double t) {
    const int m = static_cast<int>(k.t.size()) - 1;
    std::vector<double> h(static_cast<std::size_t>(m)), d(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
        h[i] = k.t[i + 1] - k.t[i];
        d[i] = (k.u[i + 1] - k.u[i]) / h[i];
    }
    const auto mean = [](double h0, double d0, double h1, double d1) {
        // 3 (h0 + h1) / ((2 h1 + h0) / d0 + (h1 + 2 h0) / d1)
        return 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
    };
    std::vector<double> slope(static_cast<std::size_t>(m + 1));
    for (int i = 1; i < m; ++i)
        slope[i] = mean(h[i - 1], d[i - 1], h[i], d[i]);
    if (closed) {
        slope[0] = slope[m] = mean(h[m - 1], d[m - 1], h[0], d[0]);
    } else {
        slope[0] = d[0];
        slope[m] = d[m - 1];
    }
    if (t <= k.t[0]) return 0.0;
    if (t >= k.t[m]) return 1.0;
    int i = 0;
    while (i + 1 < m && t >= k.t[i + 1])
        ++i;
    const double s = (t - k.t[i]) / h[i];
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * k.u[i] + h10 * h[i] * slope[i] + h01 * k.u[i + 1] + h11 * h[i] * slope[i + 1];
}

const std::vector<double> kUneven = {0.0, 0.3, 0.5, 2.0, 2.1, 4.0};

}  // namespace

// [SECTION] Without times

TEST(TimingMap, WithoutTimesIsTimeOverDurationExactly) {
    for (const bool closed : {false, true}) {
        TimingMap map;
        map.assign({}, 5, closed, 4.0);
        EXPECT_FALSE(map.timed());
        EXPECT_EQ(map.endTime(), 4.0);
        for (int i = 0; i <= 1000; ++i) {
            const double t = 4.0 * i / 1000.0;
            EXPECT_EQ(map.parameter(t), t / 4.0) << t;
            EXPECT_EQ(map.rate(t), 0.25);
            EXPECT_EQ(map.time(t / 4.0), t / 4.0 * 4.0);
        }
        EXPECT_EQ(map.parameter(-1.0), 0.0);
        EXPECT_EQ(map.parameter(5.0), 1.0);
        const int m = closed ? 5 : 4;
        for (int j = 0; j < 5; ++j)
            EXPECT_EQ(map.keyTime(j), static_cast<double>(j) / m * 4.0);
    }
}

// [SECTION] With times

TEST(TimingMap, PassesThroughEveryKeyExactly) {
    for (const bool closed : {false, true}) {
        TimingMap map;
        map.assign(kUneven, 6, closed, 4.0);
        ASSERT_TRUE(map.timed());
        const int m = closed ? 6 : 5;
        for (int j = 0; j < 6; ++j) {
            EXPECT_EQ(map.keyTime(j), kUneven[j]);
            EXPECT_EQ(map.parameter(kUneven[j]), static_cast<double>(j) / m) << j;
        }
        EXPECT_EQ(map.parameter(map.endTime()), 1.0);
        EXPECT_EQ(map.endTime(), closed ? 4.0 + 4.0 / 5.0 : 4.0);
    }
}

TEST(TimingMap, MatchesAnIndependentHermiteComputation) {
    for (const bool closed : {false, true}) {
        TimingMap map;
        map.assign(kUneven, 6, closed, 4.0);
        const Knots k = knotsOf(kUneven, closed);
        for (int i = 0; i <= 4000; ++i) {
            const double t = -0.1 + (map.endTime() + 0.2) * i / 4000.0;
            EXPECT_NEAR(map.parameter(t), referenceParameter(k, closed, t), 1e-14) << t;
        }
    }
}

TEST(TimingMap, IsStrictlyIncreasingOnADenseSampling) {
    // Very uneven spacing, where a plain cubic spline would overshoot and turn back.
    const std::vector<double> times = {0.0, 0.01, 3.0, 3.02, 3.03, 9.0, 9.001};
    for (const bool closed : {false, true}) {
        TimingMap map;
        map.assign(times, 7, closed, 1.0);
        double previous = map.parameter(0.0);
        for (int i = 1; i <= 100000; ++i) {
            const double t = map.endTime() * i / 100000.0;
            const double u = map.parameter(t);
            ASSERT_GT(u, previous) << t;
            if (t < map.endTime()) {
                ASSERT_GT(map.rate(t), 0.0) << t;
            }
            previous = u;
        }
    }
}

TEST(TimingMap, IsC1AtEveryKey) {
    for (const bool closed : {false, true}) {
        TimingMap map;
        map.assign(kUneven, 6, closed, 4.0);
        const int knots = closed ? 7 : 6;
        for (int j = 0; j < knots; ++j) {
            const double t = j < 6 ? kUneven[j] : map.endTime();
            // One-sided difference quotients on either side, Richardson-extrapolated (error
            // O(e^2)), approach the same derivative.
            const double e = 1e-5;
            const auto left = [&](double step) {
                return (map.parameter(t) - map.parameter(t - step)) / step;
            };
            const auto right = [&](double step) {
                return (map.parameter(t + step) - map.parameter(t)) / step;
            };
            if (t > 0.0) {
                EXPECT_NEAR(2.0 * left(e / 2) - left(e), map.rate(t), 1e-6 * map.rate(t)) << j;
            }
            if (t < map.endTime()) {
                EXPECT_NEAR(2.0 * right(e / 2) - right(e), map.rate(t), 1e-6 * map.rate(t)) << j;
            }
            // The derivative of each cubic, evaluated just inside its end, tends to the knot's.
            if (t > 0.0) {
                EXPECT_NEAR(map.rate(t - 1e-12), map.rate(t), 1e-9) << j;
            }
        }
        if (closed) {
            EXPECT_EQ(map.rate(0.0), map.rate(map.endTime()));
        }
    }
}

TEST(TimingMap, EvenTimesReproduceTheLinearMap) {
    for (const bool closed : {false, true}) {
        const int m = closed ? 4 : 3;
        std::vector<double> times;
        for (int j = 0; j < 4; ++j)
            times.push_back(static_cast<double>(j) / m * 2.0);
        TimingMap map;
        map.assign(times, 4, closed, 99.0);
        EXPECT_DOUBLE_EQ(map.endTime(), 2.0);
        for (int i = 0; i <= 1000; ++i) {
            const double t = 2.0 * i / 1000.0;
            EXPECT_NEAR(map.parameter(t), t / 2.0, 1e-15) << t;
            EXPECT_NEAR(map.rate(t), 0.5, 1e-14) << t;
        }
    }
}

TEST(TimingMap, HoldsBeforeTheFirstKeyAndAfterTheEnd) {
    TimingMap map;
    map.assign(std::vector<double>{1.0, 2.0, 4.0}, 3, false, 4.0);
    EXPECT_EQ(map.parameter(0.0), 0.0);
    EXPECT_EQ(map.parameter(0.5), 0.0);
    EXPECT_EQ(map.rate(0.5), 0.0);
    EXPECT_EQ(map.parameter(5.0), 1.0);
    EXPECT_EQ(map.rate(5.0), 0.0);
    EXPECT_EQ(map.time(0.0), 1.0);
    EXPECT_EQ(map.time(1.0), 4.0);
}

TEST(TimingMap, InverseReturnsTheTimeOfEveryParameter) {
    TimingMap map;
    map.assign(kUneven, 6, false, 4.0);
    for (int i = 0; i <= 1000; ++i) {
        const double u = i / 1000.0;
        const double t = map.time(u);
        // Neighbouring times differ in u by about rate x ulp(t): a few ulps of u.
        EXPECT_NEAR(map.parameter(t), u, 4e-15) << u;
    }
    for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(map.time(j / 5.0), kUneven[j], 1e-14);
}

TEST(TimingMap, EvaluationAllocatesNothing) {
    TimingMap map;
    map.assign(kUneven, 6, true, 4.0);
    double sum = 0.0;
    const test::AllocationScope counter;
    for (int i = 0; i < 1000; ++i) {
        const double t = 0.005 * i;
        sum += map.parameter(t) + map.rate(t) + map.time(t / 5.0);
    }
    EXPECT_EQ(counter.count(), 0u);
    EXPECT_GT(sum, 0.0);
}

// [SECTION] From a spec

TEST(TimingMap, ReadsTheSpecsTimesOrItsEvenSpacing) {
    MotionSpec spec;
    spec.keyPoses.resize(3);
    TimingMap map;
    map.assign(spec, 6.0);
    EXPECT_FALSE(map.timed());
    EXPECT_EQ(map.keyTime(1), 3.0);
    spec.keyPoses[0].time = 0.0;
    spec.keyPoses[1].time = 1.0;
    spec.keyPoses[2].time = 5.0;
    map.assign(spec, 6.0);
    EXPECT_TRUE(map.timed());
    EXPECT_EQ(map.endTime(), 5.0);
    EXPECT_EQ(map.parameter(1.0), 0.5);
}

TEST(MotionSpecValidate, TimesAreAllOrNoneFiniteAndStrictlyIncreasing) {
    MotionSpec spec;
    spec.keyPoses.resize(3);
    EXPECT_FALSE(validate(spec));
    spec.keyPoses[0].time = 0.0;
    std::optional<FieldError> e = validate(spec);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->field, "keyposes[1].time");
    EXPECT_NE(e->message.find("either every key pose has a time or none has"), std::string::npos);
    spec.keyPoses[1].time = 1.0;
    spec.keyPoses[2].time = 1.0;
    e = validate(spec);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->field, "keyposes[2].time");
    EXPECT_NE(e->message.find("greater than keyposes[1].time (1)"), std::string::npos);
    spec.keyPoses[2].time = std::nan("");
    ASSERT_TRUE(validate(spec));
    EXPECT_EQ(validate(spec)->field, "keyposes[2].time");
    spec.keyPoses[2].time = 2.5;
    EXPECT_FALSE(validate(spec));
    spec.keyPoses[0].time = -0.5;
    ASSERT_TRUE(validate(spec));
    EXPECT_EQ(validate(spec)->field, "keyposes[0].time");
    spec.keyPoses[0] = KeyPose{};
    ASSERT_TRUE(validate(spec));
    EXPECT_EQ(validate(spec)->field, "keyposes[1].time");
    EXPECT_NE(validate(spec)->message.find("unexpected"), std::string::npos);
}

// [SECTION] Speeds over time

namespace {

MotionSpec wavySpec() {
    MotionSpec spec;
    spec.keyPoses = {
        KeyPose{Vec3(0, 0, 0), Quat(1, 0, 0, 0)}, KeyPose{Vec3(2, 1, 0), Quat(0.8, 0, 0.6, 0)},
        KeyPose{Vec3(3, 0, 1), Quat(0.6, 0.8, 0, 0)}, KeyPose{Vec3(5, 0, 0), Quat(1, 0, 0, 0)}};
    spec.subdivision = {Scheme::Jarek, 3, 0.5};
    return spec;
}

}  // namespace

TEST(TimedSpeedProfile, WithoutTimesPerUIsTheSpeedProfileExactly) {
    Motion motion;
    const MotionSpec spec = wavySpec();
    motion.update(spec);
    TimingMap map;
    map.assign(spec, 4.0);
    std::vector<double> linear(257), angular(257), refLinear(257), refAngular(257);
    speedProfile(motion.path(), refLinear, refAngular);
    timedSpeedProfile(motion.path(), map, false, linear, angular);
    EXPECT_EQ(linear, refLinear);
    EXPECT_EQ(angular, refAngular);
    timedSpeedProfile(motion.path(), map, true, linear, angular);
    for (std::size_t i = 0; i < linear.size(); ++i) {
        EXPECT_DOUBLE_EQ(linear[i], refLinear[i] / 4.0);
        EXPECT_DOUBLE_EQ(angular[i], refAngular[i] / 4.0);
    }
}

TEST(TimedSpeedProfile, WithTimesSamplesEvenlyInTimeAndScalesByDuDtPerSecond) {
    Motion motion;
    MotionSpec spec = wavySpec();
    const double times[] = {0.0, 0.4, 2.0, 3.0};
    for (std::size_t j = 0; j < 4; ++j)
        spec.keyPoses[j].time = times[j];
    motion.update(spec);
    TimingMap map;
    map.assign(spec, 4.0);
    std::vector<double> perU(31), perUAngular(31), perSecond(31), perSecondAngular(31);
    timedSpeedProfile(motion.path(), map, false, perU, perUAngular);
    timedSpeedProfile(motion.path(), map, true, perSecond, perSecondAngular);
    for (std::size_t i = 0; i < perU.size(); ++i) {
        const double t = static_cast<double>(i) / 30.0 * map.endTime();
        const double u = map.parameter(t);
        int segment = 0;
        double local = 0.0;
        motion.path().locate(u, segment, local);
        const double speed =
            glm::length(segmentDerivatives(motion.path(), segment, local).velocity);
        EXPECT_EQ(perU[i], speed) << i;
        EXPECT_EQ(perSecond[i], speed * map.rate(t)) << i;
    }
}
