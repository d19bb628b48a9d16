#include "experiment/metrics/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace serene {

double coverage(const std::vector<long>& cell_counts) {
  if (cell_counts.empty()) return 0.0;
  const auto filled = std::count_if(cell_counts.begin(), cell_counts.end(), [](long c) { return c > 0; });
  return static_cast<double>(filled) / static_cast<double>(cell_counts.size());
}

double uniformity(const std::vector<long>& cell_counts) {
  long total = 0;
  for (long c : cell_counts) total += c;
  if (total == 0) return 0.0;
  const double q = 1.0 / static_cast<double>(cell_counts.size());
  double divergence = 0.0;  // JS = (KL(p||m) + KL(q||m)) / 2, m = (p + q)/2
  for (long c : cell_counts) {
    const double p = static_cast<double>(c) / static_cast<double>(total);
    const double m = 0.5 * (p + q);
    if (p > 0) divergence += 0.5 * p * std::log(p / m);
    divergence += 0.5 * q * std::log(q / m);
  }
  return 1.0 - std::sqrt(std::max(0.0, divergence));
}

std::vector<long> cell_counts(const BdGrid& grid, const PolicySet& policies) {
  std::vector<long> counts(grid.cell_count(), 0);
  for (std::size_t i = 0; i < policies.size(); ++i) ++counts[grid.cell_of(policies.bd(i))];
  return counts;
}

namespace {

// Calls visit(outcomes, i) for every policy of the archives rewarded in an
// area (area >= 0 and reward > 0), archive by archive, in row order.
template <class Visit>
void for_each_rewarded(const std::vector<NamedArchive>& archives, Visit visit) {
  for (const NamedArchive& archive : archives) {
    const Evaluations& outcomes = archive.policies->outcomes;
    for (std::size_t i = 0; i < archive.policies->size(); ++i)
      if (outcomes.area[i] >= 0 && outcomes.reward[i] > 0) visit(outcomes, i);
  }
}

}  // namespace

std::vector<double> max_reward_per_area(const std::vector<NamedArchive>& archives, int reward_areas) {
  std::vector<double> best(reward_areas, 0.0);
  for_each_rewarded(archives, [&best](const Evaluations& outcomes, std::size_t i) {
    best[outcomes.area[i]] = std::max(best[outcomes.area[i]], outcomes.reward[i]);
  });
  return best;
}

double qd_score(const BdGrid& grid, const std::vector<NamedArchive>& archives) {
  // Only rewarded policies add to the score: they are few beside the archives,
  // and sorting them by cell costs less than a pass over every cell.
  std::vector<std::pair<std::size_t, double>> rewarded;  // (cell, reward)
  for_each_rewarded(archives, [&](const Evaluations& outcomes, std::size_t i) {
    rewarded.emplace_back(grid.cell_of(outcomes.bd_of(i)), outcomes.reward[i]);
  });
  std::sort(rewarded.begin(), rewarded.end());
  double score = 0.0;  // each cell's best, the last of its run, summed in cell order
  for (std::size_t i = 0; i < rewarded.size(); ++i)
    if (i + 1 == rewarded.size() || rewarded[i + 1].first != rewarded[i].first) score += rewarded[i].second;
  return score;
}

RunMetrics::RunMetrics(const ProblemInfo& problem)
    : grid_(problem), cell_counts_(grid_.cell_count(), 0), exploration_cell_counts_(grid_.cell_count(), 0) {
  totals_.max_reward.assign(problem.reward_areas, 0.0);
  totals_.max_reward_archive.assign(problem.reward_areas, 0.0);
  totals_.evals_area.assign(problem.reward_areas, 0);
}

void RunMetrics::observe(const Evaluations& batch, bool exploration) {
  for (std::size_t i = 0; i < batch.size(); ++i) observe(batch, i, exploration);
}

void RunMetrics::observe(const Evaluations& batch, std::size_t i, bool exploration) {
  const std::size_t cell = grid_.cell_of(batch.bd_of(i));
  ++cell_counts_[cell];
  if (exploration) ++exploration_cell_counts_[cell];
  const int area = batch.area[i];
  if (area >= 0 && batch.reward[i] > 0) {
    ++totals_.evals_area[area];
    totals_.max_reward[area] = std::max(totals_.max_reward[area], batch.reward[i]);
  } else {
    ++totals_.evals_exploration;
  }
  ++totals_.evaluations;
}

MetricsRow RunMetrics::row() const {
  MetricsRow row = totals_;
  row.coverage = coverage(cell_counts_);
  row.coverage_exploration = coverage(exploration_cell_counts_);
  row.uniformity = uniformity(cell_counts_);
  return row;
}

}  // namespace serene
