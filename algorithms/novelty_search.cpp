#include "algorithms/novelty_search.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "algorithms/genome_ops.hpp"
#include "algorithms/novelty.hpp"

namespace serene {

NoveltySearch::NoveltySearch(const AlgorithmSettings& shared, std::size_t genome_size)
    : shared_(shared),
      random_(shared.seed),
      population_(genome_size),
      offspring_(genome_size),
      parents_(genome_size),
      archive_(genome_size) {
  if (shared.population < 1 || shared.offspring_per_parent < 1 || shared.archive_additions < 0)
    throw std::invalid_argument("novelty search needs population >= 1, offspring >= 1, archive additions >= 0");
}

void NoveltySearch::run(EvaluationBudget& budget) {
  initialize(budget);
  while (!budget.exhausted()) step(budget);
}

void NoveltySearch::initialize(EvaluationBudget& budget) {
  const std::size_t count = std::min<long>(shared_.population, budget.remaining());
  const std::size_t genes = population_.genome_size();
  population_.genomes.resize(count, genes);
  for (std::size_t i = 0; i < count; ++i) sample_genome(random_, population_.genomes.row(i), genes);
  budget.evaluate(population_);
  population_novelty_.assign(count, 0.0);
}

void NoveltySearch::step(EvaluationBudget& budget) {
  const std::size_t genes = population_.genome_size();
  const std::size_t parents = population_.size();
  const std::size_t count =
      std::min<long>(static_cast<long>(parents) * shared_.offspring_per_parent, budget.remaining());
  if (count == 0) return;
  mutate_parents(random_, population_.genomes, shared_.offspring_per_parent, count, shared_.sigma,
                 offspring_.genomes);
  budget.evaluate(offspring_);

  const std::size_t candidates = parents + count;
  gather_reference_bds(reference_bds_);
  const std::size_t dims = population_.bd_dims();
  const NoveltyIndex index(reference_bds_.data(), reference_bds_.size() / dims, dims, shared_.novelty_k);
  std::vector<double> novelty(candidates);
  for (std::size_t j = 0; j < candidates; ++j) novelty[j] = index.of_member(j);

  const std::vector<std::size_t> survivors =
      select_survivors(novelty, std::min<std::size_t>(shared_.population, candidates));
  PolicySet next(genes);
  population_novelty_.clear();
  for (const std::size_t j : survivors) {
    next.append(j < parents ? population_ : offspring_, j < parents ? j : j - parents);
    population_novelty_.push_back(novelty[j]);
  }

  const std::size_t additions = std::min<std::size_t>(shared_.archive_additions, count);
  for (std::size_t pick : random_.choose(count, additions)) archive_.append(offspring_, pick);
  parents_ = std::move(population_);
  population_ = std::move(next);
}

std::vector<std::size_t> NoveltySearch::select_survivors(const std::vector<double>& novelty,
                                                        std::size_t count) const {
  // Most novel first; equal novelty keeps parents before offspring.
  std::vector<std::size_t> order(novelty.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return novelty[a] > novelty[b]; });
  order.resize(count);
  return order;
}

void NoveltySearch::gather_reference_bds(std::vector<double>& bds) const {
  bds.assign(population_.outcomes.bd.begin(), population_.outcomes.bd.end());
  bds.insert(bds.end(), offspring_.outcomes.bd.begin(), offspring_.outcomes.bd.end());
  bds.insert(bds.end(), archive_.outcomes.bd.begin(), archive_.outcomes.bd.end());
  if (extra_reference_) bds.insert(bds.end(), extra_reference_->outcomes.bd.begin(), extra_reference_->outcomes.bd.end());
}

}  // namespace serene
