#include "experiment/metrics/metrics_log.hpp"

#include <stdexcept>

namespace serene {

MetricsLog::MetricsLog(const ProblemInfo& problem, long row_every, const Algorithm* archives_of)
    : row_every_(row_every), reward_areas_(problem.reward_areas), archives_of_(archives_of), metrics_(problem) {
  if (row_every <= 0) throw std::invalid_argument("metrics row interval must be positive");
}

void MetricsLog::evaluated(const Evaluations& batch, std::size_t i, long evaluation) {
  metrics_.observe(batch, i, phases_.counts().empty() || phases_.current() == 0);
  phases_.evaluated(batch, i, evaluation);
  if ((evaluation + 1) % row_every_ == 0) rows_.push_back(row());
}

void MetricsLog::finish() {
  const MetricsRow last = row();
  if (!rows_.empty() && rows_.back().evaluations == last.evaluations)
    rows_.back() = last;  // the same counts, and the archives as the run returns them
  else
    rows_.push_back(last);
}

MetricsRow MetricsLog::row() const {
  MetricsRow result = metrics_.row();
  result.evals_phase = phases_.counts();
  if (archives_of_) {
    const std::vector<NamedArchive> archives = archives_of_->archives();
    result.max_reward_archive = max_reward_per_area(archives, reward_areas_);
    result.qd_score = qd_score(metrics_.grid(), archives);
  }
  return result;
}

}  // namespace serene
