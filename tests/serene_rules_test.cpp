// SERENE's rules one by one, on hand-made inputs: the Pareto front, the
// stagnation window, the improvement, sigma_i, the novelty of outside points
// and the budget's phase counts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "algorithms/emitter.hpp"
#include "algorithms/improvement.hpp"
#include "algorithms/novelty.hpp"
#include "algorithms/pareto.hpp"
#include "algorithms/stagnation.hpp"
#include "support/metered_budget.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::MeteredBudget;

using Front = std::vector<std::size_t>;

TEST(ParetoFront, KeepsTheNonDominatedInInputOrder) {
  // (0.5, 0.5) is dominated by (1, 1); (2, -1) by (2, 0), equal on the first coordinate.
  EXPECT_EQ(first_pareto_front({{1, 1}, {2, 0}, {0, 2}, {0.5, 0.5}, {2, -1}}), (Front{0, 1, 2}));
  EXPECT_EQ(first_pareto_front({{0, 0}, {3, 3}, {1, 2}}), (Front{1}));
}

TEST(ParetoFront, DuplicatesAndTiesShareTheFront) {
  EXPECT_EQ(first_pareto_front({{1, 1}, {1, 1}, {0, 1}}), (Front{0, 1}));
  EXPECT_EQ(first_pareto_front({{2, 2}, {2, 2}, {2, 2}}), (Front{0, 1, 2}));
  // Equal on one coordinate, better on the other: only the better one.
  EXPECT_EQ(first_pareto_front({{1, 0.5}, {1, 0.75}}), (Front{1}));
  EXPECT_EQ(first_pareto_front({{0.3, 1}, {0.2, 1}}), (Front{0}));
  EXPECT_EQ(first_pareto_front({{5, -1}}), (Front{0}));
  EXPECT_TRUE(first_pareto_front({}).empty());
}

TEST(Stagnation, WindowIsTheSpecFormula) {
  EXPECT_EQ(stagnation_window(228, 6), 880u);  // the arm
  EXPECT_EQ(stagnation_window(63, 6), 330u);   // HardMaze
  EXPECT_EQ(stagnation_window(94, 6), 433u);   // curling: 1880 / 6 rounded down
  EXPECT_EQ(stagnation_window(0, 6), 120u);
}

// `window` generations rising by 0.01, preceded by `older` generations of `old_value`.
std::vector<double> rising(std::size_t window, std::size_t older = 0, double old_value = 0) {
  std::vector<double> rewards(older, old_value);
  for (std::size_t g = 0; g < window; ++g) rewards.push_back(0.01 * g);
  return rewards;
}

TEST(Stagnation, JudgedOnlyOnceMoreThanTheWindowRan) {
  const std::size_t window = 120;
  const std::vector<double> flat(window, 0.5);
  EXPECT_FALSE(has_stagnated(flat, 1, window));  // exactly B generations: not yet
  EXPECT_TRUE(has_stagnated(std::vector<double>(window + 1, 0.5), 1, window));
  EXPECT_FALSE(has_stagnated({}, 1, window));
  EXPECT_THROW(has_stagnated(flat, 1, 39), std::invalid_argument);
}

TEST(Stagnation, RisingRewardsGoOn) {
  EXPECT_FALSE(has_stagnated(rising(121), 1, 120));
  // Only the last B generations count: an old, higher reward is forgotten.
  EXPECT_FALSE(has_stagnated(rising(120, 1, 10.0), 1, 120));
  EXPECT_TRUE(has_stagnated(rising(119, 2, 10.0), 1, 120));  // now it is inside the window
}

TEST(Stagnation, EitherTheMaxOrTheMedianNotImprovingStops) {
  const std::size_t window = 100;
  auto history = [&](double first_fill, double first_peak, double last_fill, double last_peak) {
    std::vector<double> rewards(window + 1, 0.0);  // rewards[0] falls outside the window
    for (std::size_t g = 1; g <= kStagnationEnds; ++g) rewards[g] = first_fill;
    rewards[kStagnationEnds] = first_peak;
    for (std::size_t g = window + 1 - kStagnationEnds; g <= window; ++g) rewards[g] = last_fill;
    rewards[window] = last_peak;
    return rewards;
  };
  // Both improve: go on.
  EXPECT_FALSE(has_stagnated(history(0.5, 0.6, 0.7, 0.8), 1, window));
  // The max improves, the median falls: stop.
  EXPECT_TRUE(has_stagnated(history(0.5, 0.5, 0.4, 0.9), 1, window));
  // The median improves, the max does not: stop.
  EXPECT_TRUE(has_stagnated(history(0.1, 1.0, 0.9, 0.9), 1, window));
  // Ties stop ("not better"); the smallest improvement of both goes on.
  EXPECT_TRUE(has_stagnated(history(0.5, 0.8, 0.5, 0.9), 1, window));
  EXPECT_TRUE(has_stagnated(history(0.5, 0.8, 0.6, 0.8), 1, window));
  EXPECT_FALSE(has_stagnated(history(0.5, 0.8, std::nextafter(0.5, 1.0), std::nextafter(0.8, 1.0)), 1, window));
}

TEST(Stagnation, MedianOfTwentyIsTheMeanOfTheMiddlePair) {
  // First 20: 0..19 (max 19, median 9.5). Last 20: ten 9s, nine 10s and a
  // 100 (max 100, median 9.5): the medians tie, so stop.
  std::vector<double> rewards(41, 0.0);  // rewards[0] falls outside the window
  for (std::size_t g = 0; g < 20; ++g) rewards[1 + g] = static_cast<double>(g);
  for (std::size_t g = 0; g < 20; ++g) rewards[21 + g] = g < 10 ? 9.0 : 10.0;
  rewards[40] = 100.0;
  EXPECT_TRUE(has_stagnated(rewards, 1, 40));
  rewards[21] = 11.0;  // now nine 9s: median (10 + 10) / 2 = 10 > 9.5
  EXPECT_FALSE(has_stagnated(rewards, 1, 40));
}

TEST(Stagnation, PoolsTheRewardsOfEveryMemberOfTheEndGenerations) {
  // Two members a generation and a window of 50: generation 0 falls outside,
  // 1-20 and 31-50 are its ends, 21-30 (rewards 9, never compared) between.
  auto history = [](std::array<double, 2> first, std::array<double, 2> last) {
    std::vector<double> rewards = {100.0, 100.0};
    for (int g = 1; g <= 50; ++g) {
      const std::array<double, 2> members = g <= 20 ? first : g <= 30 ? std::array<double, 2>{9.0, 9.0} : last;
      rewards.insert(rewards.end(), members.begin(), members.end());
    }
    return rewards;
  };
  // The max rises 1 -> 1.5 but the median of the 40 rewards falls
  // (0.8 + 1) / 2 = 0.9 -> (0.1 + 1.5) / 2 = 0.8: stop, though each
  // generation's best rose.
  EXPECT_TRUE(has_stagnated(history({1.0, 0.8}, {1.5, 0.1}), 2, 50));
  // The median rises to (0.4 + 1.5) / 2 = 0.95 too: go on.
  EXPECT_FALSE(has_stagnated(history({1.0, 0.8}, {1.5, 0.4}), 2, 50));
  // The max ties: stop.
  EXPECT_TRUE(has_stagnated(history({1.0, 0.8}, {1.0, 0.95}), 2, 50));
  // Exactly 50 generations: not judged yet.
  const std::vector<double> full = history({1.0, 0.8}, {1.5, 0.1});
  EXPECT_FALSE(has_stagnated(std::vector<double>(full.begin() + 2, full.end()), 2, 50));
  EXPECT_THROW(has_stagnated({1.0, 2.0, 3.0}, 2, 50), std::invalid_argument);
}

TEST(Improvement, LastHalfMinusFirstHalfOfTheBootstrap) {
  const std::vector<double> means = {0.1, 0.2, 0.3, 0.5, 0.5, 0.8};
  EXPECT_DOUBLE_EQ(emitter_improvement(means, 0, 6), (0.5 + 0.5 + 0.8) / 3 - (0.1 + 0.2 + 0.3) / 3);
  EXPECT_EQ(emitter_improvement(std::vector<double>(6, 0.4), 0, 6), 0.0);
  EXPECT_LT(emitter_improvement({0.6, 0.6, 0.6, 0.5, 0.5, 0.5}, 0, 6), 0.0);
}

TEST(Improvement, FromTheStartOfThePhase) {
  const std::vector<double> means = {0.0, 0.0, 0.0, 0.1, 0.2, 0.4, 0.8, 0.9, 1.0, 1.0};
  // From generation 3 on: 7 generations, lambda/2 = 3 on each side.
  EXPECT_DOUBLE_EQ(emitter_improvement(means, 3, 6), (0.9 + 1.0 + 1.0) / 3 - (0.1 + 0.2 + 0.4) / 3);
  // From generation 6 on: 4 generations, 2 on each side.
  EXPECT_DOUBLE_EQ(emitter_improvement(means, 6, 6), (1.0 + 1.0) / 2 - (0.8 + 0.9) / 2);
  // From generation 7 on: 3 generations, 1 on each side (the ends never overlap).
  EXPECT_DOUBLE_EQ(emitter_improvement(means, 7, 6), 1.0 - 0.9);
  EXPECT_DOUBLE_EQ(emitter_improvement(means, 8, 6), 0.0);
  // From generation 9 on only the current population: no step ran.
  EXPECT_EQ(emitter_improvement(means, 9, 6), 0.0);
  EXPECT_THROW(emitter_improvement(means, 11, 6), std::logic_error);
}

PolicySet genomes_with_ids(std::vector<std::vector<double>> genomes, std::vector<long> ids) {
  PolicySet policies(genomes.front().size());
  for (const auto& genome : genomes) policies.genomes.append_row(genome.data());
  policies.outcomes.resize(genomes.size(), 0);
  policies.evaluation = ids;
  return policies;
}

TEST(EmitterSigma, NearestOtherGenomeOverThree) {
  const std::vector<double> ancestor = {0, 0, 0};
  // The ancestor itself (evaluation 7) is in the population and does not count.
  const PolicySet population = genomes_with_ids({{0, 0, 0}, {3, 4, 0}}, {7, 1});
  const PolicySet offspring = genomes_with_ids({{0, 0, 2}, {0, 6, 0}}, {2, 3});
  EXPECT_DOUBLE_EQ(initial_emitter_sigma(ancestor.data(), 7, {&population}), 5.0 / 3);
  EXPECT_DOUBLE_EQ(initial_emitter_sigma(ancestor.data(), 7, {&population, &offspring}), 2.0 / 3);
}

TEST(EmitterSigma, FallsBackWhenTheNearestIsAtZero) {
  const std::vector<double> ancestor = {1, 2};
  const PolicySet twin = genomes_with_ids({{1, 2}, {4, 6}}, {3, 4});  // same genome, another policy
  EXPECT_EQ(initial_emitter_sigma(ancestor.data(), 9, {&twin}), kFallbackEmitterSigma);
  const PolicySet only_itself = genomes_with_ids({{1, 2}}, {9});
  EXPECT_EQ(initial_emitter_sigma(ancestor.data(), 9, {&only_itself}), kFallbackEmitterSigma);
}

TEST(NoveltyOfOutsidePoints, DroppingTheNearestIsTheReleasedCodesRule) {
  Random random(4);
  std::vector<double> bds(2 * 60);
  for (double& x : bds) x = random.uniform();
  const NoveltyIndex index(bds.data(), 60, 2);
  for (int q = 0; q < 20; ++q) {
    const double point[2] = {random.uniform(), random.uniform()};
    const double dropped = index.of_point_dropping_nearest(point);
    EXPECT_EQ(dropped, brute_force_novelty_of_point_dropping_nearest(bds.data(), 60, 2, point));
    EXPECT_GT(dropped, index.of_point(point));  // the nearest neighbour is the smallest distance
  }
  // For a member both rules drop the member itself.
  for (std::size_t m = 0; m < 60; m += 7) EXPECT_EQ(index.of_point_dropping_nearest(&bds[2 * m]), index.of_member(m));
  const double lone[2] = {0.5, 0.5};
  EXPECT_EQ(NoveltyIndex(bds.data(), 1, 2).of_point_dropping_nearest(lone), 0.0);
}

TEST(EvaluationBudget, CountsEvaluationsPerPhase) {
  testing::ToyTask task;
  MeteredBudget metered_budget(task, 500, 100);
  EvaluationBudget& budget = metered_budget.budget;
  budget.set_phases({"a", "b"});
  PolicySet batch(4);
  batch.genomes.resize(150, 4);
  budget.evaluate(batch);
  budget.enter_phase(1);
  batch.genomes.resize(70, 4);
  budget.evaluate(batch);
  metered_budget.log.finish();
  EXPECT_EQ(metered_budget.log.rows()[0].evals_phase, (std::vector<long>{100, 0}));  // a row inside the first batch
  EXPECT_EQ(metered_budget.log.rows().back().evals_phase, (std::vector<long>{150, 70}));
  EXPECT_THROW(budget.enter_phase(2), std::logic_error);
  EXPECT_THROW(budget.set_phases({"late"}), std::logic_error);
}

}  // namespace
}  // namespace serene
