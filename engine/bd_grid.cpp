#include "engine/bd_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serene {

BdGrid::BdGrid(const ProblemInfo& problem, int cells_per_axis)
    : cells_(cells_per_axis),
      lower_(problem.bd_lower),
      width_{problem.bd_upper[0] - problem.bd_lower[0], problem.bd_upper[1] - problem.bd_lower[1]} {
  if (cells_ < 1 || !(width_[0] > 0) || !(width_[1] > 0))
    throw std::invalid_argument("BD grid needs positive cells and bounds with upper > lower");
}

std::size_t BdGrid::cell_of(const double* bd) const {
  std::size_t index[2];
  for (int d = 0; d < 2; ++d) {
    const double scaled = std::floor((bd[d] - lower_[d]) / width_[d] * cells_);
    index[d] = static_cast<std::size_t>(std::clamp(scaled, 0.0, static_cast<double>(cells_ - 1)));
  }
  return index[0] * cells_ + index[1];
}

}  // namespace serene
