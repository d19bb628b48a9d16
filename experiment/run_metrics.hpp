#pragma once
// The run's metrics against evaluations (docs/spec.md §5), over every evaluated
// policy of every phase.
#include <cstddef>
#include <vector>

#include "engine/bd_grid.hpp"
#include "algorithms/policy_set.hpp"

namespace serene {

struct MetricsRow {
  long evaluations = 0;
  double coverage = 0.0;
  double uniformity = 0.0;
  std::vector<double> max_reward;  // per area, running max (0 until rewarded)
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

class RunMetrics {
 public:
  explicit RunMetrics(const ProblemInfo& problem);

  void observe(const Evaluations& batch);
  // Policy i of the batch alone, so that rows can fall inside a batch.
  void observe(const Evaluations& batch, std::size_t i);
  MetricsRow row() const;
  const BdGrid& grid() const { return grid_; }

 private:
  BdGrid grid_;
  std::vector<long> cell_counts_;
  MetricsRow totals_;  // coverage/uniformity filled in by row()
};

}  // namespace serene
