#pragma once
// MAP-Elites (Mouret & Clune 2015; docs/spec.md §4): a grid of elites over the
// BD bounds (the paper's 50 x 50; --cells, --grid cvt), seeded with random
// genomes, then batches of children, each a sigma-mutated copy of an elite
// drawn uniformly from the grid.
#include <optional>

#include "algorithms/algorithm.hpp"
#include "algorithms/grid_archive.hpp"
#include "algorithms/map_elites_settings.hpp"
#include "engine/random.hpp"

namespace serene {

class MapElites : public Algorithm {
 public:
  MapElites(const AlgorithmSettings& shared, const MapElitesSettings& map_elites, std::size_t genome_size);

  void run(EvaluationBudget& budget) override;
  // "elite_archive": the grid's elites in cell order, at every moment of the
  // run (empty before it).
  std::vector<NamedArchive> archives() const override {
    return {{"elite_archive", grid_ ? &grid_->elites() : &no_elites_}};
  }
  std::vector<NamedValue> summary() const override;

  // The grid, once run() has built it over the task's BD bounds.
  const GridArchive& grid() const;

 private:
  AlgorithmSettings shared_;
  MapElitesSettings map_elites_;
  std::size_t genome_size_;
  Random random_;
  std::optional<GridArchive> grid_;
  PolicySet batch_;
  PolicySet no_elites_;  // the archive before run()
};

// Evaluates up to `count` random N(0, 1) genomes (clipped), as the budget
// allows, and inserts them into the grid: how ME and CMA-ME begin.
void seed_grid(GridArchive& grid, int count, Random& random, PolicySet& batch, EvaluationBudget& budget);

}  // namespace serene
