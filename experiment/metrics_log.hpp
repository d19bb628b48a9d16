#pragma once
// The rows of metrics.csv, kept by observing the run's budget: the run's
// metrics (docs/spec.md §5) and its evaluations per phase at every multiple of
// `row_every` evaluations, so that rows of different runs line up whatever
// their batch sizes.
#include <vector>

#include "algorithms/evaluation_budget.hpp"
#include "experiment/phase_counts.hpp"
#include "experiment/run_metrics.hpp"

namespace serene {

class MetricsLog : public BudgetObserver {
 public:
  MetricsLog(const ProblemInfo& problem, long row_every = 1000);

  void phases_declared(const std::vector<std::string>& names) override { phases_.phases_declared(names); }
  void phase_entered(std::size_t phase) override { phases_.phase_entered(phase); }
  void evaluated(const Evaluations& batch, std::size_t i, long evaluation) override;

  // Appends the final row if the last evaluation did not already get one.
  void finish();
  const std::vector<MetricsRow>& rows() const { return rows_; }
  const std::vector<std::string>& phase_names() const { return phases_.names(); }
  const RunMetrics& metrics() const { return metrics_; }

 private:
  long row_every_;
  RunMetrics metrics_;
  PhaseCounts phases_;
  std::vector<MetricsRow> rows_;

  MetricsRow row() const;
};

}  // namespace serene
