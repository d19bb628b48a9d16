#include "algorithms/cma_me.hpp"

#include <algorithm>
#include <stdexcept>

#include "algorithms/map_elites.hpp"

namespace serene {

CmaMe::CmaMe(const AlgorithmSettings& shared, const MapElitesSettings& map_elites, const CmaMeSettings& cma_me,
             std::size_t genome_size)
    : map_elites_(map_elites),
      cma_me_(cma_me),
      genome_size_(genome_size),
      random_(shared.seed),
      batch_(genome_size),
      no_elites_(genome_size) {
  if (map_elites.initial < 1) throw std::invalid_argument("CMA-ME needs at least 1 initial genome");
  if (cma_me.emitters < 1) throw std::invalid_argument("CMA-ME needs at least 1 emitter");
  emitters_.assign(cma_me.emitters, OptimizingEmitter(genome_size, cma_me.population, cma_me.sigma0, cma_me.ranking));
}

void CmaMe::run(EvaluationBudget& budget) {
  if (budget.problem().genome_size != genome_size_)
    throw std::invalid_argument("CMA-ME: the task's genome size differs from the algorithm's");
  grid_.emplace(budget.problem(), map_elites_);
  seed_grid(*grid_, map_elites_.initial, random_, batch_, budget);
  for (OptimizingEmitter& emitter : emitters_) emitter.start(grid_->random_elite(random_));

  const std::size_t lambda = static_cast<std::size_t>(cma_me_.population);
  const std::size_t generation = emitters_.size() * lambda;
  while (!budget.exhausted()) {
    batch_.genomes.resize(generation, genome_size_);
    for (std::size_t e = 0; e < emitters_.size(); ++e) emitters_[e].ask(random_, batch_.genomes.row(e * lambda));
    // The last generation is cut to the budget; it only fills the grid.
    const std::size_t count = std::min<long>(generation, budget.remaining());
    batch_.genomes.resize(count, genome_size_);
    budget.evaluate(batch_);
    const std::vector<Insertion> insertions = grid_->insert(batch_);
    if (count < generation) break;
    ++generations_;
    for (std::size_t e = 0; e < emitters_.size(); ++e) {
      const std::string restart = emitters_[e].tell(&insertions[e * lambda], &batch_.outcomes.reward[e * lambda]);
      if (restart.empty()) continue;
      ++restarts_[restart];
      emitters_[e].start(grid_->random_elite(random_));
    }
  }
}

const GridArchive& CmaMe::grid() const {
  if (!grid_) throw std::logic_error("CMA-ME: the grid exists only once run() has started");
  return *grid_;
}

std::vector<NamedValue> CmaMe::summary() const {
  long total = 0;
  for (const auto& [reason, count] : restarts_) total += count;
  std::vector<NamedValue> values = {{"elites", static_cast<double>(grid_ ? grid_->size() : 0)},
                                    {"generations", static_cast<double>(generations_)},
                                    {"restarts", static_cast<double>(total)}};
  for (const auto& [reason, count] : restarts_) values.push_back({"restarts_" + reason, static_cast<double>(count)});
  return values;
}

}  // namespace serene
