#include "algorithms/map_elites.hpp"

#include <algorithm>
#include <stdexcept>

#include "algorithms/genome_ops.hpp"

namespace serene {

void seed_grid(GridArchive& grid, int count, Random& random, PolicySet& batch, EvaluationBudget& budget) {
  const std::size_t genes = batch.genome_size();
  const std::size_t rows = std::min<long>(count, budget.remaining());
  batch.genomes.resize(rows, genes);
  for (std::size_t i = 0; i < rows; ++i) sample_genome(random, batch.genomes.row(i), genes);
  budget.evaluate(batch);
  grid.insert(batch);
}

MapElites::MapElites(const AlgorithmSettings& shared, const MapElitesSettings& map_elites, std::size_t genome_size)
    : shared_(shared),
      map_elites_(map_elites),
      genome_size_(genome_size),
      random_(shared.seed),
      batch_(genome_size),
      no_elites_(genome_size) {
  if (map_elites.initial < 1 || map_elites.batch < 1)
    throw std::invalid_argument("MAP-Elites needs at least 1 initial genome and batches of at least 1 child");
}

void MapElites::run(EvaluationBudget& budget) {
  if (budget.problem().genome_size != genome_size_)
    throw std::invalid_argument("MAP-Elites: the task's genome size differs from the algorithm's");
  grid_.emplace(budget.problem(), map_elites_);
  seed_grid(*grid_, map_elites_.initial, random_, batch_, budget);
  while (!budget.exhausted()) {
    const std::size_t count = std::min<long>(map_elites_.batch, budget.remaining());
    batch_.genomes.resize(count, genome_size_);
    for (std::size_t c = 0; c < count; ++c)
      mutate_genome(random_, grid_->random_elite(random_), batch_.genomes.row(c), genome_size_, shared_.sigma);
    budget.evaluate(batch_);
    grid_->insert(batch_);
  }
}

const GridArchive& MapElites::grid() const {
  if (!grid_) throw std::logic_error("MAP-Elites: the grid exists only once run() has started");
  return *grid_;
}

std::vector<NamedValue> MapElites::summary() const {
  return {{"elites", static_cast<double>(grid_ ? grid_->size() : 0)}};
}

}  // namespace serene
