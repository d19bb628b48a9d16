#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numeric>

#include "algorithms/cma_es.hpp"

namespace serene {
namespace {

using Objective = std::function<double(const double*, std::size_t)>;

double sphere(const double* x, std::size_t n) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += x[i] * x[i];
  return sum;
}

double rosenbrock(const double* x, std::size_t n) {
  double sum = 0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    sum += 100 * (x[i] * x[i] - x[i + 1]) * (x[i] * x[i] - x[i + 1]) + (x[i] - 1) * (x[i] - 1);
  return sum;
}

struct Outcome {
  double best = INFINITY;
  long evaluations = 0;
  CmaStop stop = CmaStop::none;
  double sigma = 0;
  std::vector<double> mean;
};

// Minimises f from `start` until the best value is below `target`, CMA-ES
// stops, or `budget` evaluations are spent; the default population.
Outcome minimise(const Objective& f, const std::vector<double>& start, double sigma0, double target, long budget,
                 std::uint64_t seed = 1) {
  const std::size_t n = start.size();
  CmaEs cma(start.data(), n, sigma0, CmaEs::default_lambda(n));
  Random random(seed);
  std::vector<double> samples(cma.lambda() * n), values(cma.lambda());
  std::vector<std::size_t> ranking(cma.lambda());
  Outcome outcome;
  while (outcome.evaluations < budget && outcome.best >= target && cma.stop() == CmaStop::none) {
    cma.ask(random, samples.data());
    for (int k = 0; k < cma.lambda(); ++k) values[k] = f(&samples[k * n], n);
    outcome.evaluations += cma.lambda();
    std::iota(ranking.begin(), ranking.end(), std::size_t{0});
    std::stable_sort(ranking.begin(), ranking.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    outcome.best = std::min(outcome.best, values[ranking[0]]);
    cma.tell(ranking, values);
  }
  outcome.stop = cma.stop();
  outcome.sigma = cma.sigma();
  outcome.mean.assign(cma.mean().data(), cma.mean().data() + n);
  return outcome;
}

// Evaluations to 1e-8 measured here (seeds 1-3), of the order CMA-ES with its
// default population is known to need: 1.3e3-1.4e3 on the 10-D sphere,
// 1.05e4-1.09e4 on the 100-D sphere (linear in n), 5.6e3-7e3 on the 10-D
// Rosenbrock. The budgets leave a margin of about 1.5x.
TEST(CmaEs, ConvergesOnTheSphereIn10Dimensions) {
  const Outcome outcome = minimise(sphere, std::vector<double>(10, 1.0), 0.5, 1e-8, 2000);
  EXPECT_LT(outcome.best, 1e-8) << outcome.evaluations;  // 1410 evaluations
}

TEST(CmaEs, ConvergesOnTheSphereIn100Dimensions) {
  const Outcome outcome = minimise(sphere, std::vector<double>(100, 1.0), 0.5, 1e-8, 15000);
  EXPECT_LT(outcome.best, 1e-8) << outcome.evaluations;  // 10455 evaluations
}

TEST(CmaEs, ConvergesOnRosenbrockIn10Dimensions) {
  // From the origin CMA-ES finds the global minimum at (1, ..., 1).
  const Outcome outcome = minimise(rosenbrock, std::vector<double>(10, 0.0), 0.5, 1e-8, 10000);
  EXPECT_LT(outcome.best, 1e-8) << outcome.evaluations;  // 6580 evaluations
  for (double x : outcome.mean) EXPECT_NEAR(x, 1.0, 1e-3);
}

TEST(CmaEs, DescendsRosenbrockIn100Dimensions) {
  // Down to 1e-8 the 100-D Rosenbrock takes 5.1e5 evaluations here (about
  // 30 s, too slow for the suite). Its first stretch, from f(0) = 99 to
  // below 80, takes 5.5e4 to 6.1e4 (seeds 1-3): the covariance must already
  // have learnt the curved valley for that.
  const Outcome outcome = minimise(rosenbrock, std::vector<double>(100, 0.0), 0.5, 80, 80000);
  EXPECT_LT(outcome.best, 80) << outcome.evaluations;  // 60503 evaluations
}

TEST(CmaEs, OneSeedFixesTheRun) {
  const Outcome a = minimise(rosenbrock, std::vector<double>(10, 0.0), 0.5, 0, 2000, 4);
  const Outcome b = minimise(rosenbrock, std::vector<double>(10, 0.0), 0.5, 0, 2000, 4);
  const Outcome c = minimise(rosenbrock, std::vector<double>(10, 0.0), 0.5, 0, 2000, 5);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_NE(a.mean, c.mean);
}

TEST(CmaEs, AFlatObjectiveStopsByTolFunAfterItsHistory) {
  // 10 + ceil(30 n / lambda) generations of equal values: 10 + 30 for n = lambda = 10.
  const Outcome outcome = minimise([](const double*, std::size_t) { return 1.0; }, std::vector<double>(10, 0.0), 0.5,
                                   -INFINITY, 100000);
  EXPECT_EQ(outcome.stop, CmaStop::tol_fun);
  EXPECT_EQ(outcome.evaluations, 40 * 10);
}

// One generation of a CMA-ES with lambda = 6 (mu = 3) in 4 dimensions, told
// `values` ranked as `ranking`; its stop.
CmaStop stop_after_one(const std::vector<double>& values, const std::vector<std::size_t>& ranking,
                       CmaFitnessStops stops) {
  const std::vector<double> mean(4, 0.0);
  CmaEs cma(mean.data(), 4, 0.5, 6, INFINITY, stops);
  Random random(1);
  std::vector<double> samples(6 * 4);
  cma.ask(random, samples.data());
  cma.tell(ranking, values);
  return cma.stop();
}

TEST(CmaEs, FlatFitnessStopsWhenTheMuBestRankedValuesAreEqual) {
  const CmaFitnessStops flat{true, true};
  const std::vector<std::size_t> by_index = {0, 1, 2, 3, 4, 5};
  // The first three ranked are equal, the others differ: flat.
  EXPECT_EQ(stop_after_one({2, 2, 2, 1, 0, 5}, by_index, flat), CmaStop::flat_fitness);
  EXPECT_EQ(stop_after_one({2, 2, 2 + 5e-13, 1, 0, 5}, by_index, flat), CmaStop::flat_fitness);
  EXPECT_EQ(stop_after_one({2, 2, 2 + 2e-12, 1, 0, 5}, by_index, flat), CmaStop::none);
  // It reads the caller's ranking: samples 3, 4, 5 first are not flat.
  EXPECT_EQ(stop_after_one({2, 2, 2, 1, 0, 5}, {3, 4, 5, 0, 1, 2}, flat), CmaStop::none);
  // Only when asked for: by default equal values stop only by tol_fun, after its history.
  EXPECT_EQ(stop_after_one(std::vector<double>(6, 0.0), by_index, {}), CmaStop::none);
}

TEST(CmaEs, WithoutTolFunAFlatObjectiveRunsOn) {
  // As AFlatObjectiveStopsByTolFunAfterItsHistory, with that stop off.
  const std::vector<double> mean(10, 0.0);
  CmaEs cma(mean.data(), 10, 0.5, 10, INFINITY, {false, false});
  Random random(1);
  std::vector<double> samples(10 * 10);
  std::vector<std::size_t> ranking(10);
  std::iota(ranking.begin(), ranking.end(), std::size_t{0});
  for (int generation = 0; generation < 100; ++generation) {
    cma.ask(random, samples.data());
    cma.tell(ranking, std::vector<double>(10, 1.0));
  }
  EXPECT_EQ(cma.stop(), CmaStop::none);
}

TEST(CmaEs, ConvergenceBeyondTolFunStopsByTolX) {
  // The fourth root of the sphere ranks the samples as the sphere does (the
  // same run), but its values stay apart long after sigma has collapsed.
  const Outcome outcome = minimise([](const double* x, std::size_t n) { return std::sqrt(std::sqrt(sphere(x, n))); },
                                   std::vector<double>(10, 1.0), 0.5, -INFINITY, 100000);
  EXPECT_EQ(outcome.stop, CmaStop::tol_x);
  EXPECT_LT(outcome.sigma, 1e-10);
}

TEST(CmaEs, AnIllConditionedEllipsoidStopsByConditionCov) {
  // Axis scales 1 to 1e9: the learnt covariance's condition number reaches 1e18 > 1e14.
  const Outcome outcome = minimise(
      [](const double* x, std::size_t n) {
        double sum = 0;
        for (std::size_t i = 0; i < n; ++i) sum += std::pow(1e18, double(i) / (n - 1)) * x[i] * x[i];
        return sum;
      },
      std::vector<double>(4, 1.0), 0.5, -INFINITY, 100000);
  EXPECT_EQ(outcome.stop, CmaStop::condition_cov);
}

TEST(CmaEs, ATooSmallSigmaOnASlopeStopsByTolXUp) {
  const Outcome outcome =
      minimise([](const double* x, std::size_t) { return x[0]; }, std::vector<double>(10, 0.0), 1e-10, -INFINITY, 100000);
  EXPECT_EQ(outcome.stop, CmaStop::tol_x_up);
}

TEST(CmaEs, StepsBelowTheMeansPrecisionStopByNoEffect) {
  // Every coordinate at 1e10: a step along any axis is lost in rounding.
  const Outcome axis = minimise(sphere, std::vector<double>(10, 1e10), 1e-8, -INFINITY, 100000);
  EXPECT_EQ(axis.stop, CmaStop::no_effect_axis);
  // Only the first one there: the steps along it are lost, C learns that,
  // and the principal axes of the other two (mu = 3 steps span them) still
  // move the mean; the coordinate does not.
  std::vector<double> start(3, 0.0);
  start[0] = 1e10;
  const Outcome coordinate = minimise(sphere, start, 1e-8, -INFINITY, 100000);
  EXPECT_EQ(coordinate.stop, CmaStop::no_effect_coord);
}

TEST(CmaEs, SamplesStayWithinTheBound) {
  const std::vector<double> mean(5, 4.9);
  CmaEs cma(mean.data(), 5, 2.0, 20, 5.0);
  Random random(1);
  std::vector<double> samples(20 * 5);
  cma.ask(random, samples.data());
  for (double x : samples) {
    EXPECT_LE(x, 5.0);
    EXPECT_GE(x, -5.0);
  }
  EXPECT_NE(std::count(samples.begin(), samples.end(), 5.0), 0);
}

TEST(CmaEs, RefusesBadUse) {
  const std::vector<double> mean(3, 0.0);
  EXPECT_THROW(CmaEs(mean.data(), 3, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(CmaEs(mean.data(), 3, 0.5, 1), std::invalid_argument);
  CmaEs cma(mean.data(), 3, 0.5, 10);
  std::vector<std::size_t> ranking(10);
  std::iota(ranking.begin(), ranking.end(), std::size_t{0});
  EXPECT_THROW(cma.tell(ranking, std::vector<double>(10, 0.0)), std::logic_error);  // nothing asked
  Random random(1);
  std::vector<double> samples(30);
  cma.ask(random, samples.data());
  EXPECT_THROW(cma.tell({0, 1}, std::vector<double>(10, 0.0)), std::invalid_argument);  // fewer than mu
}

}  // namespace
}  // namespace serene
