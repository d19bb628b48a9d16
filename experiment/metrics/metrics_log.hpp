#pragma once
// The rows of metrics.csv, kept by observing the run's budget: the run's
// metrics (docs/spec.md §5) and its evaluations per phase at every multiple of
// `row_every` evaluations, so that rows of different runs line up whatever
// their batch sizes.
//
// A row's archive max reward and QD score read the algorithm's archives() as they are
// when the row's evaluation is made: a row inside a batch sees them as the
// algorithm left them before evaluating that batch (for NS, as of the last
// completed generation). The final row is read after the run, from the
// archives the run returns. Reading them costs their size per row, small
// beside a row's 1000 evaluations. Coverage of exploration counts the
// evaluations of phase 0 (SERENE's NS phase), or all of them for an
// algorithm without phases.
#include <vector>

#include "algorithms/evaluation_budget.hpp"
#include "experiment/metrics/phase_counts.hpp"
#include "experiment/metrics/run_metrics.hpp"

namespace serene {

class MetricsLog : public BudgetObserver {
 public:
  // Without an algorithm, the archive max reward and the QD score stay 0.
  MetricsLog(const ProblemInfo& problem, long row_every = 1000, const Algorithm* archives_of = nullptr);

  void phases_declared(const std::vector<std::string>& names) override { phases_.phases_declared(names); }
  void phase_entered(std::size_t phase) override { phases_.phase_entered(phase); }
  void evaluated(const Evaluations& batch, std::size_t i, long evaluation) override;

  // Appends the final row, or reads it again if the last evaluation made one.
  void finish();
  const std::vector<MetricsRow>& rows() const { return rows_; }
  const std::vector<std::string>& phase_names() const { return phases_.names(); }
  const RunMetrics& metrics() const { return metrics_; }
  // The row as of now, between batches (the Python module's metrics).
  MetricsRow row() const;

 private:
  long row_every_;
  int reward_areas_;
  const Algorithm* archives_of_;
  RunMetrics metrics_;
  PhaseCounts phases_;
  std::vector<MetricsRow> rows_;
};

}  // namespace serene
