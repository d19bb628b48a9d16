#pragma once
// Progress of a run on a terminal: evaluations done, rate, ETA. Silent when
// stderr is not a terminal (CI logs) or when not wanted (--quiet: campaign
// runs side by side would garble each other's line).
#include <chrono>
#include <string>

namespace serene {

class ProgressLine {
 public:
  ProgressLine(std::string label, bool wanted);
  void update(long done, long total);
  // Ends the line (if one was drawn).
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace serene
