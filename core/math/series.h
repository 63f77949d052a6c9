// Scalar functions for exponentials on rotation and rigid-motion groups, accurate for every
// angle: the closed forms lose all precision near 0, so small arguments use their series.
#pragma once

#include <cmath>

namespace motionlab::detail {

// sin(x) / x, given sin(x) (so callers that have it pay no second sine).
inline double sinc(double x, double sinX) {
    if (std::abs(x) < 1e-4) {
        const double x2 = x * x;
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
    }
    return sinX / x;
}

// sin(x) / x.
inline double sinc(double x) {
    return sinc(x, std::sin(x));
}

// (x - sin x) / x^3, from the sine of x. Series below 0.25 (error < 1e-17 there).
inline double xMinusSinOverX3(double x, double sinX) {
    if (std::abs(x) < 0.25) {
        const double x2 = x * x;
        return 1.0 / 6.0 -
               x2 * (1.0 / 120.0 -
                     x2 * (1.0 / 5040.0 -
                           x2 * (1.0 / 362880.0 - x2 * (1.0 / 39916800.0 - x2 / 6227020800.0))));
    }
    return (x - sinX) / (x * x * x);
}

// (1 - (x/2) cot(x/2)) / x^2, the coefficient of the SE(3) logarithm's second-order term, given
// cot(x/2) (a screw has it from its quaternion, so no trigonometry is needed). Defined for
// |x| < 2 pi; series below 0.1.
inline double logCoefficient(double x, double cotHalf) {
    if (std::abs(x) < 0.1) {
        const double x2 = x * x;
        return 1.0 / 12.0 +
               x2 * (1.0 / 720.0 + x2 * (1.0 / 30240.0 + x2 * (1.0 / 1209600.0 + x2 / 47900160.0)));
    }
    return (1.0 - 0.5 * x * cotHalf) / (x * x);
}

}  // namespace motionlab::detail
