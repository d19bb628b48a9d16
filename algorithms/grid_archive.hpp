#pragma once
// MAP-Elites' archive: one elite per cell of an ArchiveGrid over the task's BD
// bounds (the paper's 50 x 50 in 2-D by default), kept as flat arrays (a
// PolicySet with a row per cell, plus occupancy). Insertion is a batch operation.
#include <cstdint>
#include <memory>
#include <vector>

#include "algorithms/archive_grid.hpp"
#include "algorithms/policy_set.hpp"
#include "engine/random.hpp"

namespace serene {

// What inserting a batch did with each of its policies.
enum class Insertion : std::uint8_t {
  rejected,      // lost to the incumbent
  outranked,     // would have entered alone, but a better one of the batch (or a later
                 // equal one) took its cell
  replaced_tie,  // replaced an incumbent of equal reward
  improved,      // replaced an incumbent of lower reward
  new_cell,      // filled an empty cell
};

class GridArchive {
 public:
  // Over the grid `settings` ask for (by default grid_cells_per_axis(bd_dims)
  // cells along each axis).
  explicit GridArchive(const ProblemInfo& problem, const MapElitesSettings& settings = {});

  // Within the batch only the best policy of each cell (highest reward; the
  // later one on ties) competes with the incumbent, and replaces it if its
  // reward is >= the incumbent's (docs/spec.md §4). Returns one entry per policy.
  std::vector<Insertion> insert(const PolicySet& batch);

  std::size_t size() const { return filled_.size(); }
  std::size_t cell_count() const { return grid_->cell_count(); }
  const ArchiveGrid& grid() const { return *grid_; }
  bool occupied(std::size_t cell) const { return occupied_[cell] != 0; }
  // Policy row `cell` is that cell's elite where occupied.
  const PolicySet& cells() const { return cells_; }
  // The genome of an elite drawn uniformly among the occupied cells.
  const double* random_elite(Random& random) const;
  // The elites, in cell order, as of the last insert. Rebuilt when first
  // read after an insert: a run reads them at each metrics row, not at
  // each batch.
  const PolicySet& elites() const;

 private:
  std::unique_ptr<const ArchiveGrid> grid_;
  PolicySet cells_;
  std::vector<std::uint8_t> occupied_;
  std::vector<std::size_t> filled_;       // occupied cells, in the order they were filled
  std::vector<long> batch_best_;          // scratch: batch row of each cell's best, -1 for none
  mutable PolicySet elites_;
  mutable bool elites_current_ = false;
};

}  // namespace serene
