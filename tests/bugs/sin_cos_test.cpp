// The bug world's own sine and cosine (bugs/sin_cos.h) against the C library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bugs/sin_cos.h"
#include "support/test_support.h"

using namespace motionlab;
using namespace motionlab::test;

TEST(BugTrig, SinCosAgreesWithTheCLibraryToAUnitInTheLastPlace) {
    Random rng(77);
    double worst = 0.0;
    for (int i = 0; i < 200000; ++i) {
        // Mostly headings in [-pi, pi], some anywhere up to 1e5, some tiny, some near k pi/2.
        double a = rng.uniform(-kPi, kPi);
        if (i % 7 == 0) a = rng.uniform(-1e5, 1e5);
        if (i % 11 == 0) a = rng.uniform(-1e-8, 1e-8);
        if (i % 13 == 0) a = (i % 8) * kPi / 2 + rng.uniform(-1e-12, 1e-12);
        const SinCos sc = sinCos(a);
        const double ds = std::abs(sc.sin - std::sin(a)), dc = std::abs(sc.cos - std::cos(a));
        worst = std::max({worst, ds, dc});
        ASSERT_LE(ds, 2.3e-16) << a;
        ASSERT_LE(dc, 2.3e-16) << a;
        ASSERT_LE(sc.sin * sc.sin + sc.cos * sc.cos, 1 + 5e-16);
    }
    EXPECT_GT(worst, 0.0);  // it is not the C library
    EXPECT_EQ(sinCos(0.0).cos, 1.0);
    EXPECT_EQ(sinCos(0.0).sin, 0.0);
    EXPECT_EQ(sinCos(1e300).sin, std::sin(1e300));  // beyond its range: the C library's
    EXPECT_EQ(sinCos(-kPi / 2).sin, -1.0);
}
