#include "algorithms/stagnation.hpp"

#include <algorithm>
#include <stdexcept>

namespace serene {

namespace {

struct EndSummary {
  double max;
  double median;
};

// Over kStagnationEnds generations of `members` rewards each: an even count,
// so the median is the mean of the middle pair.
EndSummary summarize(std::vector<double>::const_iterator begin, std::size_t members) {
  std::vector<double> sorted(begin, begin + kStagnationEnds * members);
  std::sort(sorted.begin(), sorted.end());
  const std::size_t half = sorted.size() / 2;
  return {sorted.back(), (sorted[half - 1] + sorted[half]) / 2};
}

}  // namespace

std::size_t stagnation_window(std::size_t genome_size, int emitter_population) {
  if (emitter_population < 1) throw std::invalid_argument("the emitter population must be at least 1");
  return 120 + 20 * genome_size / static_cast<std::size_t>(emitter_population);
}

bool has_stagnated(const std::vector<double>& rewards, std::size_t members, std::size_t window) {
  if (window < 2 * kStagnationEnds)
    throw std::invalid_argument("the stagnation window must hold at least 40 generations");
  if (members < 1 || rewards.size() % members != 0)
    throw std::invalid_argument("stagnation needs the same number of rewards, at least 1, every generation");
  if (rewards.size() / members <= window) return false;
  const auto first = summarize(rewards.end() - window * members, members);
  const auto last = summarize(rewards.end() - kStagnationEnds * members, members);
  return first.max >= last.max || first.median >= last.median;
}

}  // namespace serene
