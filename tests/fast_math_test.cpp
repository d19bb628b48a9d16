// --math fast's exp, sin and cos (engine/fast_math.hpp) against the C
// library's over the ranges the tasks use, with bounds a few ulps wide: a
// wrong coefficient, a term left out or a wrong part of ln 2 or pi/2 is off
// by 1e-12 or more. And the sigmoid built on exp saturates at any finite input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/fast_math.hpp"
#include "engine/math_mode.hpp"
#include "engine/network.hpp"

namespace serene {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();  // 2^-52

// The largest relative error of fast_math::exp against std::exp over `draws` uniform inputs in [low, high].
double max_exp_relative_error(double low, double high, int draws) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> input(low, high);
  double worst = 0;
  for (int n = 0; n < draws; ++n) {
    const double x = input(rng), exact = std::exp(x);
    worst = std::max(worst, std::fabs(fast_math::exp(x) - exact) / exact);
  }
  return worst;
}

TEST(FastMath, ExpIsWithinAFewUlpsOfTheCLibrarysOverTheSigmoidsRange) {
  // The network's sums of random N(0, 1) genomes stay within +-40; the clamp's range is covered too.
  EXPECT_LT(max_exp_relative_error(-40, 40, 2000000), 4 * kUlp);
  EXPECT_LT(max_exp_relative_error(-708, 708, 200000), 4 * kUlp);
  EXPECT_LT(max_exp_relative_error(-1e-3, 1e-3, 100000), 2 * kUlp);
  EXPECT_EQ(fast_math::exp(0.0), 1.0);
}

TEST(FastMath, ExpSaturatesInsteadOfOverflowingAndKeepsNan) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {710.0, 1e4, 1e308, inf}) {
    EXPECT_TRUE(std::isfinite(fast_math::exp(x))) << x;
    EXPECT_GT(fast_math::exp(x), 1e307) << x;
  }
  for (double x : {-746.0, -1e4, -1e308, -inf}) {
    EXPECT_GT(fast_math::exp(x), 0.0) << x;
    EXPECT_LT(fast_math::exp(x), 1e-307) << x;
  }
  EXPECT_TRUE(std::isnan(fast_math::exp(std::nan(""))));
  // The activation is then exactly +-1 far out, as the C library's is, never NaN.
  for (double z : {40.0, 800.0, 1e300, inf}) {
    EXPECT_EQ(bipolar_sigmoid<FastMath>(z), 1.0) << z;
    EXPECT_EQ(bipolar_sigmoid<FastMath>(-z), -1.0) << z;
  }
  EXPECT_TRUE(std::isnan(bipolar_sigmoid<FastMath>(std::nan(""))));
}

TEST(FastMath, SinAndCosAreWithinAnUlpOfOneOverTheTasksAngles) {
  // The arm's absolute link angles reach tens of radians; HardMaze's and Curling's stay within +-2 pi.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-100, 100), small(-M_PI / 4, M_PI / 4);
  double worst = 0, worst_relative = 0;
  for (int n = 0; n < 2000000; ++n) {
    const double x = angle(rng);
    double s, c;
    fast_math::sincos(x, s, c);
    worst = std::max({worst, std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))});
    const double y = small(rng);
    fast_math::sincos(y, s, c);
    worst_relative = std::max(worst_relative, std::fabs(s - std::sin(y)) / std::fabs(std::sin(y)));
  }
  EXPECT_LT(worst, 2 * kUlp);
  EXPECT_LT(worst_relative, 4 * kUlp);
  // Each quadrant's signs and roles, at its middle.
  for (int q = -8; q <= 8; ++q) {
    const double x = q * M_PI / 2 + M_PI / 4;
    double s, c;
    fast_math::sincos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 2 * kUlp) << q;
    EXPECT_NEAR(c, std::cos(x), 2 * kUlp) << q;
  }
}

TEST(FastMath, AFastControllerIsWithinRoundingOfTheExactOne) {
  const NetworkShape shape{20, 5, 2, 20};
  const Controller exact(shape), fast(shape, MathMode::fast);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gene(0.0, 1.0);
  std::vector<double> genome(exact.genome_size()), x(20), a(20), b(20), scratch(exact.scratch_size());
  double worst = 0;
  bool any_differs = false;
  for (int n = 0; n < 2000; ++n) {
    for (double& g : genome) g = gene(rng);
    for (double& v : x) v = gene(rng);
    exact.forward(genome.data(), x.data(), a.data(), scratch.data());
    fast.forward(genome.data(), x.data(), b.data(), scratch.data());
    for (int j = 0; j < 20; ++j) {
      worst = std::max(worst, std::fabs(a[j] - b[j]));
      any_differs |= a[j] != b[j];
    }
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_TRUE(any_differs);  // the fast controller really uses another exp
}

}  // namespace
}  // namespace serene
