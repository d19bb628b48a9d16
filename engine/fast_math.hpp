#pragma once
// exp, sin and cos of our own for --math fast (engine/math_mode.hpp): not the
// C library's bits, a few units in the last place from the true values (the
// bounds are tested in tests/fast_math_test.cpp), and inline and free of
// branches and tables, so that loops over many values vectorise.
//
// Both reduce the argument by a multiple of a constant (ln 2, pi/2) split into
// two or three parts, the high ones with trailing zero bits so that k times
// them is exact (Cody and Waite), then sum a polynomial on the small
// remainder: Chebyshev fits of the function on the remainder's interval (near
// minimax; mpmath.chebyfit at 80 digits, rounded to double), summed in
// Estrin's scheme, whose short dependency chains matter where one robot's
// step waits on the last (HardMaze). The nearest integer k comes from adding
// 1.5 * 2^52, which leaves k in the low bits of the sum: no conversion to an
// integer type, which SSE2 lacks for vectors of doubles.
#include <cstdint>
#include <cstring>

namespace serene::fast_math {

namespace detail {

inline std::uint64_t bits_of(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}

inline double from_bits(std::uint64_t bits) {
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

// All ones if a > b, else 0, for a, b < 2^63: the sign of b - a. Integer
// operations SSE2 has for vectors; a comparison of doubles may trap, so GCC
// would keep it a branch, and SSE2 has no comparison of 64-bit integers.
inline std::uint64_t greater_mask(std::uint64_t a, std::uint64_t b) { return 0 - ((b - a) >> 63); }

// x with its magnitude at most `limit` (positive, finite); NaN stays NaN.
inline double clamped_magnitude(double x, double limit) {
  constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  const std::uint64_t bits = bits_of(x), magnitude = bits & ~kSign, limit_bits = bits_of(limit);
  const std::uint64_t nan = greater_mask(magnitude, bits_of(__builtin_inf()));
  const std::uint64_t clamp = greater_mask(magnitude, limit_bits) & ~nan;
  return from_bits((magnitude & ~clamp) | (limit_bits & clamp) | (bits & kSign));
}

// x + kRoundingShift rounds x to an integer (|x| < 2^51, round to nearest),
// which the low bits of the sum hold in two's complement.
constexpr double kRoundingShift = 0x1.8p52;

}  // namespace detail

// Inputs are clamped to [-708, 708]: exp(-708) is still a normal double,
// exp(708) still finite, so 2^k is built from its exponent bits alone and a
// sigmoid of any z saturates without inf. NaN stays NaN.
inline double exp(double x) {
  using namespace detail;
  constexpr double kLog2e = 1.4426950408889634;
  // ln 2 = kLn2High + kLn2Low, kLn2High with its low 24 bits zero: k * kLn2High is exact for |k| < 2^24.
  constexpr double kLn2High = 0x1.62e42ffp-1;
  constexpr double kLn2Low = -0x1.718432a1b0e26p-35;
  x = clamped_magnitude(x, 708.0);
  const double shifted = x * kLog2e + kRoundingShift;
  const double k = shifted - kRoundingShift;
  const double r = (x - k * kLn2High) - k * kLn2Low;  // |r| <= ln 2 / 2 (and a rounding)
  // e^r to degree 11: the fit is within 3.2e-18 of it on |r| <= ln 2 / 2.
  const double r2 = r * r, r4 = r2 * r2;
  const double p01 = 1.0 + r;
  const double p23 = 0x1.0000000000011p-1 + 0x1.555555555555ap-3 * r;
  const double p45 = 0x1.555555554f0cfp-5 + 0x1.111111110f225p-7 * r;
  const double p67 = 0x1.6c16c187fbe02p-10 + 0x1.a01a01b14378fp-13 * r;
  const double p89 = 0x1.a01991ac8730ap-16 + 0x1.71ddf5749d126p-19 * r;
  const double p1011 = 0x1.28b4057f44145p-22 + 0x1.af631d0059becp-26 * r;
  const double p = (p01 + p23 * r2) + r4 * ((p45 + p67 * r2) + r4 * (p89 + p1011 * r2));
  // 2^k: k + 1023 in the exponent field (k in -1021..1021 after the clamp).
  const double two_to_k = from_bits((bits_of(shifted) + 1023) << 52);
  return p * two_to_k;
}

// sin x and cos x at once. x = k pi/2 + r with |r| <= pi/4 (and a rounding);
// the quadrant k mod 4 picks which of sin r, cos r and their negatives each
// is, by bit operations. Accurate to a few ulps for |x| up to about 10^5
// (then k pi/2's three parts lose bits); every task's angles stay far below.
inline void sincos(double x, double& sine, double& cosine) {
  using namespace detail;
  constexpr double kTwoOverPi = 0.63661977236758134;
  // pi/2 in three parts, the first two with their low 28 bits zero: k times them is exact for |k| < 2^24.
  constexpr double kHalfPi1 = 0x1.921fb5p0;
  constexpr double kHalfPi2 = 0x1.110b46p-26;
  constexpr double kHalfPi3 = 0x1.1a62633145c07p-54;
  const double shifted = x * kTwoOverPi + kRoundingShift;
  const double k = shifted - kRoundingShift;
  const double r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;
  const double r2 = r * r;
  // sin r = r + r^3 P(r^2), cos r = 1 - r^2/2 + r^4 Q(r^2), P and Q of degree
  // 5: within 1e-17 and 5e-19 of them on |r| <= pi/4.
  const double r4 = r2 * r2;
  const double sin_poly = (-0x1.5555555555555p-3 + 0x1.1111111110bb2p-7 * r2) +
                          r4 * ((-0x1.a01a019e83aaep-13 + 0x1.71de37968a100p-19 * r2) +
                                r4 * (-0x1.ae600b02b6262p-26 + 0x1.5e0b19f8b1451p-33 * r2));
  const double cos_poly = (0x1.5555555555555p-5 - 0x1.6c16c16c16967p-10 * r2) +
                          r4 * ((0x1.a01a019f4eb01p-16 - 0x1.27e4fa17da09ep-22 * r2) +
                                r4 * (0x1.1eeb68e93b64cp-29 - 0x1.907da367a37cbp-37 * r2));
  const double s = r + (r * r2) * sin_poly;
  const double c = (1.0 - 0.5 * r2) + r4 * cos_poly;
  // Quadrant q: sin x = s, c, -s, -c and cos x = c, -s, -c, s for q = 0..3.
  const std::uint64_t q = bits_of(shifted);
  const std::uint64_t swap = 0 - (q & 1);  // all ones in the odd quadrants
  const std::uint64_t s_bits = bits_of(s), c_bits = bits_of(c);
  const std::uint64_t sin_bits = (c_bits & swap) | (s_bits & ~swap);
  const std::uint64_t cos_bits = (s_bits & swap) | (c_bits & ~swap);
  sine = from_bits(sin_bits ^ ((q & 2) << 62));
  cosine = from_bits(cos_bits ^ (((q + 1) & 2) << 62));
}

}  // namespace serene::fast_math
