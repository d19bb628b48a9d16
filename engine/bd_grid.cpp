#include "engine/bd_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace serene {

int grid_cells_per_axis(std::size_t bd_dims) {
  if (bd_dims == 0) throw std::invalid_argument("a BD grid needs at least one dimension");
  const std::size_t budget = static_cast<std::size_t>(kGridCells) * kGridCells;
  // Does n^bd_dims fit in the budget? Multiplying stops as soon as it does not.
  const auto fits = [&](std::size_t n) {
    std::size_t cells = 1;
    for (std::size_t d = 0; d < bd_dims; ++d)
      if ((cells *= n) > budget) return false;
    return true;
  };
  std::size_t n = 2;
  while (fits(n + 1)) ++n;
  return static_cast<int>(n);
}

BdGrid::BdGrid(const ProblemInfo& problem) : BdGrid(problem, grid_cells_per_axis(problem.bd_dims())) {}

BdGrid::BdGrid(const ProblemInfo& problem, int cells_per_axis) : cells_(cells_per_axis), lower_(problem.bd_lower) {
  if (cells_ < 1 || problem.bd_dims() == 0 || problem.bd_upper.size() != problem.bd_dims())
    throw std::invalid_argument("BD grid needs positive cells and one lower and upper bound per BD dimension");
  for (std::size_t d = 0; d < problem.bd_dims(); ++d) {
    width_.push_back(problem.bd_upper[d] - problem.bd_lower[d]);
    if (!(width_.back() > 0)) throw std::invalid_argument("BD grid needs bounds with upper > lower");
    if (cell_count_ > kMaxGridCells / static_cast<std::size_t>(cells_))
      throw std::invalid_argument("BD grid would have more than " + std::to_string(kMaxGridCells) + " cells");
    cell_count_ *= static_cast<std::size_t>(cells_);
  }
}

std::size_t BdGrid::cell_of(const double* bd) const {
  std::size_t cell = 0;
  for (std::size_t d = 0; d < lower_.size(); ++d) {
    const double scaled = std::floor((bd[d] - lower_[d]) / width_[d] * cells_);
    cell = cell * cells_ + static_cast<std::size_t>(std::clamp(scaled, 0.0, static_cast<double>(cells_ - 1)));
  }
  return cell;
}

}  // namespace serene
