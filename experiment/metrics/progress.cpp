#include "experiment/metrics/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace serene {

namespace {

void write_to_stderr(const std::string& text) {
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

ProgressLine::ProgressLine(std::string label, bool wanted, double every_seconds)
    : ProgressLine(std::move(label), wanted, every_seconds, isatty(STDERR_FILENO) != 0, write_to_stderr) {}

ProgressLine::ProgressLine(std::string label, bool wanted, double every_seconds, bool terminal, Write write)
    : label_(std::move(label)),
      terminal_(terminal),
      enabled_(wanted && (terminal || every_seconds > 0)),
      every_(terminal ? 0.2 : every_seconds),
      write_(std::move(write)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(long done, long total, const std::function<MetricsRow()>& now) {
  if (!enabled_) return;
  const auto time = std::chrono::steady_clock::now();
  if (done < total && time - last_draw_ < every_) return;
  last_draw_ = time;
  const double elapsed = std::chrono::duration<double>(time - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total - done) / rate : 0.0;
  const MetricsRow row = now();
  std::string line = label_ + ": " + std::to_string(done) + "/" + std::to_string(total) + " evaluations (" +
                     formatted("%.1f", 100.0 * done / total) + "%), " + formatted("%.0f", rate) + " evals/s, ETA " +
                     formatted("%.0f", eta) + " s, coverage " + formatted("%.3f", row.coverage);
  if (!row.max_reward.empty()) {
    line += ", best reward per area";
    for (double reward : row.max_reward) line += " " + formatted("%.3f", reward);
  }
  write_(terminal_ ? "\r" + line + "   " : line + "\n");
  drawn_ = terminal_;
}

void ProgressLine::finish() {
  if (drawn_) write_("\n");
  drawn_ = false;
}

}  // namespace serene
