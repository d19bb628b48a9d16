#pragma once
// SERENE's emitter termination (docs/spec.md §4, the paper's appendix B, after the
// stagnation criterion of CMA-ES): over the last B generations, the rewards
// of the emitter's population no longer improve.
#include <cstddef>
#include <vector>

namespace serene {

// Generations compared at each end of the window.
constexpr std::size_t kStagnationEnds = 20;

// B = 120 + 20 n / M_E generations (integer division), n the genome size.
std::size_t stagnation_window(std::size_t genome_size, int emitter_population);

// `rewards` holds the rewards of the `members` policies of each generation's
// population, generation after generation, oldest first. Once more than
// `window` generations ran, the window is the last `window` of them; the
// emitter has stagnated if the max of the rewards of its first 20
// generations is >= the max of its last 20's, or their median is >= the
// median of its last 20's (docs/spec.md §4: all members count, as in the
// released code, not only each generation's best).
bool has_stagnated(const std::vector<double>& rewards, std::size_t members, std::size_t window);

}  // namespace serene
