#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/policy_set.hpp"
#include "experiment/metrics/run_metrics.hpp"

namespace serene {
namespace {

ProblemInfo unit_problem(int areas = 2) {
  ProblemInfo problem;
  problem.genome_size = 1;
  problem.reward_areas = areas;
  return problem;
}

TEST(BdGrid, CellsOfTheUnitSquare) {
  const BdGrid grid(unit_problem());
  const double origin[2] = {0, 0}, corner[2] = {0.999, 0.999}, upper[2] = {1.0, 1.0}, left[2] = {-0.1, 0.5},
               second_row[2] = {0.021, 0.0};
  EXPECT_EQ(grid.cell_count(), 2500u);
  EXPECT_EQ(grid.cell_of(origin), 0u);
  EXPECT_EQ(grid.cell_of(corner), 2499u);
  EXPECT_EQ(grid.cell_of(upper), 2499u);  // the upper bound belongs to the last cell
  EXPECT_EQ(grid.cell_of(left), 25u);     // clamped into column 0
  EXPECT_EQ(grid.cell_of(second_row), 50u);
  ProblemInfo wide = unit_problem();
  wide.bd_lower = {-1.35, -1.35};
  wide.bd_upper = {1.35, 1.35};
  const double centre[2] = {0, 0};
  EXPECT_EQ(BdGrid(wide).cell_of(centre), 25u * 50 + 25);
}

TEST(Coverage, FractionOfFilledCells) {
  std::vector<long> counts(2500, 0);
  EXPECT_EQ(coverage(counts), 0.0);
  counts[0] = 4;
  counts[17] = 1;
  counts[2499] = 9;
  EXPECT_DOUBLE_EQ(coverage(counts), 3.0 / 2500);
}

TEST(Uniformity, OneForAUniformHistogram) {
  EXPECT_NEAR(uniformity(std::vector<long>(2500, 3)), 1.0, 1e-7);
  EXPECT_EQ(uniformity(std::vector<long>(2500, 0)), 0.0);
}

TEST(Uniformity, HalfTheCellsFilledEvenly) {
  // p = 2/n on half the cells: KL(p||m) = ln(4/3), KL(q||m) = (ln(2/3) + ln 2)/2.
  std::vector<long> counts(2500, 0);
  for (std::size_t i = 0; i < counts.size(); i += 2) counts[i] = 5;
  const double js = 0.5 * std::log(4.0 / 3) + 0.25 * (std::log(2.0 / 3) + std::log(2.0));
  EXPECT_NEAR(uniformity(counts), 1 - std::sqrt(js), 1e-12);
}

TEST(Uniformity, OneCellIsTheLeastUniform) {
  std::vector<long> counts(2500, 0);
  counts[10] = 100;
  const double n = 2500, q = 1 / n, m_hot = (1 + q) / 2;
  const double js = 0.5 * std::log(1 / m_hot) + 0.5 * (q * std::log(q / m_hot) + (n - 1) * q * std::log(2.0));
  EXPECT_NEAR(uniformity(counts), 1 - std::sqrt(js), 1e-12);
  EXPECT_LT(uniformity(counts), 1 - std::sqrt(std::log(2.0)) + 0.01);
}

TEST(RunMetrics, RunningMaxRewardAndBudgetSplit) {
  RunMetrics metrics(unit_problem(2));
  Evaluations batch;
  batch.resize(4, 0);
  batch.bd = {0.1, 0.1, 0.1, 0.1, 0.9, 0.9, 0.5, 0.5};
  batch.reward = {0.0, 0.4, 0.7, 0.0};
  batch.area = {-1, 0, 1, 1};  // the last is on area 1's edge: reward 0 is not rewarded
  metrics.observe(batch);
  batch.reward = {0.2, 0.1, 0.0, 0.0};
  batch.area = {0, 0, -1, -1};
  metrics.observe(batch);
  const MetricsRow row = metrics.row();
  EXPECT_EQ(row.evaluations, 8);
  EXPECT_EQ(row.max_reward, (std::vector<double>{0.4, 0.7}));
  EXPECT_EQ(row.evals_area, (std::vector<long>{3, 1}));
  EXPECT_EQ(row.evals_exploration, 4);
  EXPECT_DOUBLE_EQ(row.coverage, 3.0 / 2500);
}

// Policies at the given BDs with the given rewards and areas (genome of 1 gene).
PolicySet policies_at(const std::vector<double>& bds, const std::vector<double>& rewards,
                      const std::vector<int>& areas) {
  PolicySet set(1);
  for (std::size_t i = 0; i < rewards.size(); ++i) {
    const double gene = static_cast<double>(i);
    set.genomes.append_row(&gene);
  }
  set.outcomes.bd = bds;
  set.outcomes.reward = rewards;
  set.outcomes.area = areas;
  set.evaluation.assign(rewards.size(), 0);
  return set;
}

TEST(QdScore, EachCellsBestRewardSummedOverTheArchives) {
  const BdGrid grid(unit_problem(2));  // cells of 0.02 x 0.02
  // Cell of (0.11, 0.11): 0.3 and 0.7; cell of (0.5, 0.5): 0.25 (area 1);
  // (0.9, 0.9): unrewarded (area -1) whatever its reward; (0.3, 0.3): reward 0.
  const PolicySet first = policies_at({0.11, 0.11, 0.115, 0.111, 0.5, 0.5, 0.9, 0.9, 0.3, 0.3},
                                      {0.3, 0.7, 0.25, 0.8, 0.0}, {0, 0, 1, -1, 0});
  // The same cell's 0.7 again (a policy in both archives counts once) and a
  // 0.5 in a cell of its own.
  const PolicySet second = policies_at({0.112, 0.119, 0.71, 0.05}, {0.7, 0.5}, {0, 1});
  EXPECT_DOUBLE_EQ(qd_score(grid, {{"a", &first}}), 0.7 + 0.25);
  EXPECT_DOUBLE_EQ(qd_score(grid, {{"a", &first}, {"b", &second}}), 0.7 + 0.25 + 0.5);
  EXPECT_EQ(qd_score(grid, {}), 0.0);
  // A grid of one cell: only the best of all counts.
  const BdGrid one_cell(unit_problem(2), 1);
  EXPECT_DOUBLE_EQ(qd_score(one_cell, {{"a", &first}, {"b", &second}}), 0.7);
}

}  // namespace
}  // namespace serene
