#pragma once
// A regular grid over the task's BD bounds, the same number of cells along
// every axis: coverage, uniformity and MAP-Elites all bin BDs with it.
#include <cstddef>
#include <vector>

#include "engine/evaluation.hpp"

namespace serene {

// Cells per axis of a 2-D grid (docs/spec.md §5).
constexpr int kGridCells = 50;
// The most cells a grid may have (about 16.8 million), so that d > 24 fails early.
constexpr std::size_t kMaxGridCells = std::size_t{1} << 24;

// Cells per axis for a `bd_dims`-dimensional BD (docs/choices.md): the most
// that keep the grid within kGridCells^2 cells, at least 2. So d = 2 is
// 50 x 50, d = 1 is 2500 cells, d = 3 is 13^3 and 8 <= d <= 11 is 2^d.
int grid_cells_per_axis(std::size_t bd_dims);

class BdGrid {
 public:
  // Throws std::invalid_argument for empty or inverted bounds, fewer than
  // one cell per axis, or more than kMaxGridCells cells.
  explicit BdGrid(const ProblemInfo& problem);
  BdGrid(const ProblemInfo& problem, int cells_per_axis);

  std::size_t cell_count() const { return cell_count_; }
  int cells_per_axis() const { return cells_; }
  // Row-major cell index (the first axis varies slowest); BDs outside the
  // bounds fall into the edge cells.
  std::size_t cell_of(const double* bd) const;

 private:
  int cells_;
  std::size_t cell_count_ = 1;
  std::vector<double> lower_;
  std::vector<double> width_;
};

}  // namespace serene
