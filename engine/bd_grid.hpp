#pragma once
// A regular grid of cells x cells over the task's BD bounds: coverage,
// uniformity and MAP-Elites all bin BDs with it.
#include <array>
#include <cstddef>

#include "engine/evaluation.hpp"

namespace serene {

constexpr int kGridCells = 50;

class BdGrid {
 public:
  explicit BdGrid(const ProblemInfo& problem, int cells_per_axis = kGridCells);

  std::size_t cell_count() const { return static_cast<std::size_t>(cells_) * cells_; }
  // Row-major cell index; BDs outside the bounds fall into the edge cells.
  std::size_t cell_of(const double* bd) const;

 private:
  int cells_;
  std::array<double, 2> lower_;
  std::array<double, 2> width_;
};

}  // namespace serene
