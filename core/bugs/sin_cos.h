// The sine and cosine the bug world uses (headings, hips, the sine swing), computed here rather
// than by the C library: every bug turns on most steps, and glibc's sincos takes its slow path
// for |a| > 0.86, a third of a bug's step. With it, the world's results rest on operations
// IEEE 754 rounds exactly (+, -, x, /, sqrt, floor, remainder), whatever the C library. The kernels
// are fdlibm's (Sun Microsystems, 1993; freely distributable), under 1 ulp; written out in plain
// double arithmetic (no contraction, no library calls) they give the same bits on every platform.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace motionlab {

struct SinCos {
    double sin, cos;
};

namespace bug_trig {

// fdlibm's __kernel_sin(x, y) and __kernel_cos(x, y) for x + y in [-pi/4, pi/4], y the tail,
// with their cases chosen through bits rather than branches (headings fall in every case, as
// good as at random): the same results.
inline double kernelSin(double x, double y) {
    constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                     S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                     S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
    const double z = x * x, v = z * x;
    const double r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    const double noTail = x + v * (S1 + z * r);
    const double withTail = x - ((z * (0.5 * y - v * r) - y) - v * S1);
    const std::uint64_t useNoTail = std::uint64_t{0} - static_cast<std::uint64_t>(y == 0.0);
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(noTail) & useNoTail) |
                                 (std::bit_cast<std::uint64_t>(withTail) & ~useNoTail));
}

inline double kernelCos(double x, double y) {
    constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                     C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                     C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
    const double z = x * x;
    const double r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    const auto high =
        static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(x) >> 32) & 0x7fffffffu;
    // qx: |x| / 4 with its low word cleared, or 0.28125 for |x| > 0.78125, or 0 for |x| < 0.3,
    // which makes the general formula fdlibm's for small |x|, 1 - (z/2 - (z r - x y)), exactly.
    const std::uint64_t quarter = high > 0x3FE90000u ? std::bit_cast<std::uint64_t>(0.28125)
                                                     : std::uint64_t{high - 0x00200000u} << 32;
    const std::uint64_t large = std::uint64_t{0} - static_cast<std::uint64_t>(high >= 0x3FD33333u);
    const double qx = std::bit_cast<double>(quarter & large);
    const double hz = 0.5 * z - qx;
    const double a = 1.0 - qx;
    return a - (hz - (z * r - x * y));
}

}  // namespace bug_trig

// sin a and cos a, for |a| <= 1e5 within 1 ulp (within 1e-26 of the true value next to the
// zeros, where the two-part reduction's tail limits it); beyond, std::sin and std::cos.
inline SinCos sinCos(double a) {
    const double t = std::abs(a);
    if (!(t <= 1e5)) return SinCos{std::sin(a), std::cos(a)};
    if (t <= 0x1.0p-27) return SinCos{a, 1.0};  // fdlibm's tiny-argument case
    constexpr double kInvPio2 = 6.36619772367581382433e-01;
    constexpr double kPio2Head = 1.57079632673412561417e+00;  // the first 33 bits of pi/2
    constexpr double kPio2Tail = 6.07710050650619224932e-11;  // pi/2 - kPio2Head
    // a = n pi/2 + r, |r| <= pi/4: n pi/2 in two parts, so that the subtraction loses nothing.
    const auto n = static_cast<std::int64_t>(t * kInvPio2 + 0.5);
    const double fn = static_cast<double>(n);
    // Exact: fn * kPio2Head has at most 50 bits, and lies within a factor 2 of t (Sterbenz).
    const double head = t - fn * kPio2Head;
    const double w = fn * kPio2Tail;
    const double y0 = head - w;
    const double y1 = (head - y0) - w;
    // n = 0 needs no case of its own: then y0 = t and y1 = 0 exactly. The quadrant picks and
    // signs the two kernels through their bits, without a branch: headings fall in every
    // quadrant, as good as at random.
    const double ks = bug_trig::kernelSin(y0, y1), kc = bug_trig::kernelCos(y0, y1);
    const auto sinBits = std::bit_cast<std::uint64_t>(ks),
               cosBits = std::bit_cast<std::uint64_t>(kc);
    const std::uint64_t swap =
        std::uint64_t{0} - static_cast<std::uint64_t>(n & 1);      // all ones if odd
    const std::uint64_t s = (sinBits & ~swap) | (cosBits & swap);  // sin r, or cos r
    const std::uint64_t c = (cosBits & ~swap) | (sinBits & swap);
    constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
    // Quadrants 2 and 3 negate the sine (and so does a < 0); quadrants 1 and 2 the cosine.
    const std::uint64_t sinSign = (static_cast<std::uint64_t>((n >> 1) & 1) << 63) ^
                                  (std::bit_cast<std::uint64_t>(a) & kSign);
    const std::uint64_t cosSign = static_cast<std::uint64_t>(((n + 1) >> 1) & 1) << 63;
    return SinCos{std::bit_cast<double>(s ^ sinSign), std::bit_cast<double>(c ^ cosSign)};
}

}  // namespace motionlab
