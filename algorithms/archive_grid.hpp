#pragma once
// How MAP-Elites' and CMA-ME's archive divides the BD bounds into cells
// (docs/spec.md §4, --grid): the paper's regular grid, the same number of
// cells along every axis (--cells), or a centroidal Voronoi tessellation
// (cvt_grid.hpp, --centroids). The run's measures (coverage, QD score) keep
// the regular grid of docs/spec.md §5 whatever the archive's.
#include <cstddef>
#include <memory>

#include "algorithms/map_elites_settings.hpp"
#include "engine/evaluation.hpp"

namespace serene {

class ArchiveGrid {
 public:
  virtual ~ArchiveGrid() = default;
  virtual std::size_t cell_count() const = 0;
  // A BD's cell; a BD outside the bounds falls into the cell nearest it.
  virtual std::size_t cell_of(const double* bd) const = 0;
};

// The regular grid's cells per axis: --cells, or for 0 the measures' own
// (grid_cells_per_axis, 50 in 2-D).
int regular_cells_per_axis(const ProblemInfo& problem, const MapElitesSettings& settings);

// The archive's cell count as `settings` ask for it over `problem`; throws
// std::invalid_argument naming the flag when the settings disagree with each
// other (--cells for a CVT, --centroids for a regular grid), when a regular
// grid would exceed kMaxGridCells, or when the elites of `genome_size` genes
// could not fit in the machine's memory.
std::size_t checked_archive_cells(const ProblemInfo& problem, const MapElitesSettings& settings,
                                  std::size_t genome_size);

std::unique_ptr<const ArchiveGrid> make_archive_grid(const ProblemInfo& problem, const MapElitesSettings& settings);

}  // namespace serene
