#pragma once
// The run's metrics against evaluations (docs/spec.md §5), over every evaluated
// policy of every phase, and the paper's readings beside them: coverage over
// the exploration phase only, and max reward over the returned archives.
#include <cstddef>
#include <vector>

#include "engine/bd_grid.hpp"
#include "algorithms/algorithm.hpp"
#include "algorithms/policy_set.hpp"

namespace serene {

struct MetricsRow {
  long evaluations = 0;
  double coverage = 0.0;
  double coverage_exploration = 0.0;  // over the exploration phase's evaluations only
  double uniformity = 0.0;
  std::vector<double> max_reward;          // per area, running max (0 until rewarded)
  std::vector<double> max_reward_archive;  // per area, over the archives at that moment
  double qd_score = 0.0;                   // over the archives at that moment
  long evals_exploration = 0;      // evaluations that earned no reward
  std::vector<long> evals_area;    // evaluations rewarded in each area
  std::vector<long> evals_phase;   // per phase of the algorithm, if it has phases
};

// Fraction of cells that hold at least one count.
double coverage(const std::vector<long>& cell_counts);
// 1 - Jensen-Shannon distance (natural log) between the normalised cell
// histogram and the uniform distribution over all cells; 0 for no counts.
double uniformity(const std::vector<long>& cell_counts);
// Cell histogram of a policy set's BDs.
std::vector<long> cell_counts(const BdGrid& grid, const PolicySet& policies);
// Per area, the highest reward of a policy rewarded in it (area >= 0 and
// reward > 0) in any of the archives; 0 for an area none is rewarded in.
std::vector<double> max_reward_per_area(const std::vector<NamedArchive>& archives, int reward_areas);
// The QD score: the sum over the grid's cells of the highest reward of a
// policy of the archives whose BD falls in the cell (0 for a cell with none
// rewarded), whatever the area. A policy in two archives counts once.
double qd_score(const BdGrid& grid, const std::vector<NamedArchive>& archives);

class RunMetrics {
 public:
  explicit RunMetrics(const ProblemInfo& problem);

  // Every policy of the batch, as exploration (or not).
  void observe(const Evaluations& batch, bool exploration = true);
  // Policy i of the batch alone, so that rows can fall inside a batch;
  // `exploration` if it was evaluated in the algorithm's exploration phase.
  void observe(const Evaluations& batch, std::size_t i, bool exploration);
  MetricsRow row() const;
  const BdGrid& grid() const { return grid_; }

 private:
  BdGrid grid_;
  std::vector<long> cell_counts_;
  std::vector<long> exploration_cell_counts_;
  MetricsRow totals_;  // coverage/uniformity filled in by row(), archives by the caller
};

}  // namespace serene
