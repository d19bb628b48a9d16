#pragma once
// A budget observed by the run's metrics log, as the task binaries run one.
#include "algorithms/evaluation_budget.hpp"
#include "experiment/metrics/metrics_log.hpp"

namespace serene::testing {

struct MeteredBudget {
  MeteredBudget(BatchEvaluator& task, long total, long row_every = 1000)
      : log(task.problem(), row_every), budget(task, total) {
    budget.add_observer(log);
  }
  MetricsLog log;
  EvaluationBudget budget;
};

}  // namespace serene::testing
