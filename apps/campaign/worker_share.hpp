#pragma once
// Which runs of a campaign a worker (an MPI rank, or the process alone) executes.
// The share depends only on the run's index in expand()'s order, never on
// which runs are already done, so every worker computes the same split.
#include <cstddef>

namespace serene {

// Run `index` of the grid goes to worker index mod workers.
inline bool runs_on_worker(std::size_t index, int worker, int workers) {
  return static_cast<int>(index % static_cast<std::size_t>(workers)) == worker;
}

}  // namespace serene
