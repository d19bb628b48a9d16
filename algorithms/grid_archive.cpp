#include "algorithms/grid_archive.hpp"

#include <stdexcept>

namespace serene {

GridArchive::GridArchive(const ProblemInfo& problem, const MapElitesSettings& settings)
    : grid_(make_archive_grid(problem, settings)),
      cells_(problem.genome_size),
      occupied_(grid_->cell_count(), 0),
      batch_best_(grid_->cell_count(), -1),
      elites_(problem.genome_size) {
  const std::size_t cells = grid_->cell_count();
  cells_.genomes.resize(cells, problem.genome_size);
  cells_.outcomes.bd_dims = problem.bd_dims();
  cells_.outcomes.resize(cells, 0);
  cells_.evaluation.assign(cells, -1);
}

std::vector<Insertion> GridArchive::insert(const PolicySet& batch) {
  if (batch.genome_size() != cells_.genome_size() || batch.outcomes.bd_dims != cells_.outcomes.bd_dims)
    throw std::invalid_argument("grid archive: batch genome size or BD dimensions differ from the archive's");
  elites_current_ = false;
  std::vector<Insertion> result(batch.size(), Insertion::rejected);
  std::vector<std::size_t> cells(batch.size());
  std::vector<std::size_t> touched;  // cells the batch reaches, in batch order
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const std::size_t cell = cells[i] = grid_->cell_of(batch.bd(i));
    long& best = batch_best_[cell];
    if (best < 0) touched.push_back(cell);
    if (best < 0 || batch.outcomes.reward[i] >= batch.outcomes.reward[best]) best = static_cast<long>(i);
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const std::size_t cell = cells[i];
    if (batch_best_[cell] != static_cast<long>(i) &&
        (!occupied(cell) || batch.outcomes.reward[i] >= cells_.outcomes.reward[cell]))
      result[i] = Insertion::outranked;
  }
  for (const std::size_t cell : touched) {
    const std::size_t i = static_cast<std::size_t>(batch_best_[cell]);
    batch_best_[cell] = -1;
    const double reward = batch.outcomes.reward[i];
    if (!occupied(cell)) {
      result[i] = Insertion::new_cell;
      occupied_[cell] = 1;
      filled_.push_back(cell);
    } else if (reward > cells_.outcomes.reward[cell]) {
      result[i] = Insertion::improved;
    } else if (reward == cells_.outcomes.reward[cell]) {
      result[i] = Insertion::replaced_tie;
    } else {
      continue;
    }
    cells_.replace(cell, batch, i);
  }
  return result;
}

const double* GridArchive::random_elite(Random& random) const {
  if (filled_.empty()) throw std::logic_error("grid archive: no elite to draw from an empty grid");
  return cells_.genomes.row(filled_[random.below(filled_.size())]);
}

const PolicySet& GridArchive::elites() const {
  if (!elites_current_) {
    elites_ = PolicySet(cells_.genome_size());
    for (std::size_t cell = 0; cell < cell_count(); ++cell)
      if (occupied(cell)) elites_.append(cells_, cell);
    elites_current_ = true;
  }
  return elites_;
}

}  // namespace serene
