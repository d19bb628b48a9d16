#include "algorithms/archive_grid.hpp"

#include <stdexcept>
#include <string>

#include "algorithms/cvt_grid.hpp"
#include "engine/bd_grid.hpp"
#include "engine/physical_memory.hpp"

namespace serene {

namespace {

class RegularGrid final : public ArchiveGrid {
 public:
  RegularGrid(const ProblemInfo& problem, int cells_per_axis) : grid_(problem, cells_per_axis) {}
  std::size_t cell_count() const override { return grid_.cell_count(); }
  std::size_t cell_of(const double* bd) const override { return grid_.cell_of(bd); }

 private:
  BdGrid grid_;
};

}  // namespace

int regular_cells_per_axis(const ProblemInfo& problem, const MapElitesSettings& settings) {
  return settings.cells > 0 ? settings.cells : grid_cells_per_axis(problem.bd_dims());
}

std::size_t checked_archive_cells(const ProblemInfo& problem, const MapElitesSettings& settings,
                                  std::size_t genome_size) {
  std::size_t cells = 1;
  if (settings.grid == GridKind::cvt) {
    if (settings.cells != 0) throw std::invalid_argument("--cells is for --grid regular; a CVT takes --centroids");
    cells = static_cast<std::size_t>(settings.centroids);
  } else {
    if (settings.centroids != kDefaultCentroids)
      throw std::invalid_argument("--centroids is for --grid cvt; a regular grid takes --cells");
    const std::size_t per_axis = static_cast<std::size_t>(regular_cells_per_axis(problem, settings));
    for (std::size_t d = 0; d < problem.bd_dims(); ++d) {
      if (cells > kMaxGridCells / per_axis)
        throw std::invalid_argument("--cells " + std::to_string(per_axis) + " on a " +
                                    std::to_string(problem.bd_dims()) + "-D BD gives more than " +
                                    std::to_string(kMaxGridCells) + " cells");
      cells *= per_axis;
    }
  }
  // Each cell holds a genome, a BD, a reward, an area and an evaluation index.
  const double bytes = 8.0 * static_cast<double>(cells) * static_cast<double>(genome_size + problem.bd_dims() + 3);
  require_physical_memory(bytes, "the grid's " + std::to_string(cells) + " cells of " + std::to_string(genome_size) +
                                     " genes");
  return cells;
}

std::unique_ptr<const ArchiveGrid> make_archive_grid(const ProblemInfo& problem, const MapElitesSettings& settings) {
  if (settings.grid == GridKind::cvt)
    return std::make_unique<CvtGrid>(problem, static_cast<std::size_t>(settings.centroids));
  return std::make_unique<RegularGrid>(problem, regular_cells_per_axis(problem, settings));
}

}  // namespace serene
