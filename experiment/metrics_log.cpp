#include "experiment/metrics_log.hpp"

#include <stdexcept>

namespace serene {

MetricsLog::MetricsLog(const ProblemInfo& problem, long row_every) : row_every_(row_every), metrics_(problem) {
  if (row_every <= 0) throw std::invalid_argument("metrics row interval must be positive");
}

void MetricsLog::evaluated(const Evaluations& batch, std::size_t i, long evaluation) {
  metrics_.observe(batch, i);
  phases_.evaluated(batch, i, evaluation);
  if ((evaluation + 1) % row_every_ == 0) rows_.push_back(row());
}

void MetricsLog::finish() {
  const MetricsRow last = row();
  if (rows_.empty() || rows_.back().evaluations != last.evaluations) rows_.push_back(last);
}

MetricsRow MetricsLog::row() const {
  MetricsRow result = metrics_.row();
  result.evals_phase = phases_.counts();
  return result;
}

}  // namespace serene
