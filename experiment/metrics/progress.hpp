#pragma once
// A run's progress: evaluations done, rate, ETA, coverage and the best reward
// per area. On a terminal, one line redrawn in place; elsewhere (a log file,
// a CI job), a line of its own every `every_seconds` (--progress-every), or
// nothing when that is 0. Silent when not wanted (--quiet: campaign runs
// side by side would garble each other's line).
#include <chrono>
#include <functional>
#include <string>

#include "experiment/metrics/run_metrics.hpp"

namespace serene {

class ProgressLine {
 public:
  using Write = std::function<void(const std::string&)>;

  // By default the line goes to stderr, and "a terminal" is whether stderr is one.
  ProgressLine(std::string label, bool wanted, double every_seconds = 0.0);
  // The same onto any `write`, on a terminal or not (the Python module: sys.stderr).
  ProgressLine(std::string label, bool wanted, double every_seconds, bool terminal, Write write);

  // `now` gives the run's metrics; it is called only when a line is drawn.
  void update(long done, long total, const std::function<MetricsRow()>& now);
  // Ends the line (if one was drawn in place).
  void finish();

 private:
  std::string label_;
  bool terminal_;
  bool enabled_;
  std::chrono::duration<double> every_;
  Write write_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace serene
