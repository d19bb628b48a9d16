#include "experiment/mpi/batch_split.hpp"

#include <stdexcept>

namespace serene {

bool SpreadRule::worth_spreading(std::size_t rows) const {
  if (rows < 2) return false;
  return seconds_per_genome_ < 0 || static_cast<double>(rows) * seconds_per_genome_ >= kMinSpreadSeconds;
}

void SpreadRule::observe(std::size_t rows, int ranks, double seconds) {
  if (rows == 0 || ranks < 1 || !(seconds >= 0)) return;
  // A spread batch takes about its largest slice's time; the messages only
  // make the estimate err towards spreading.
  const std::size_t largest_slice = (rows + static_cast<std::size_t>(ranks) - 1) / static_cast<std::size_t>(ranks);
  seconds_per_genome_ = seconds / static_cast<double>(largest_slice);
}

std::vector<std::size_t> slice_rows(std::size_t rows, int ranks) {
  if (ranks < 1) throw std::invalid_argument("a batch needs at least one rank");
  const std::size_t count = static_cast<std::size_t>(ranks);
  std::vector<std::size_t> slices(count, rows / count);
  for (std::size_t r = 0; r < rows % count; ++r) ++slices[r];
  return slices;
}

}  // namespace serene
