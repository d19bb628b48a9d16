#include "algorithms/random_search.hpp"

#include <algorithm>
#include <stdexcept>

#include "algorithms/genome_ops.hpp"

namespace serene {

RandomSearch::RandomSearch(const AlgorithmSettings& shared, std::size_t genome_size)
    : shared_(shared), random_(shared.seed), batch_(genome_size), archive_(genome_size) {
  if (shared.population < 1 || shared.archive_additions < 0)
    throw std::invalid_argument("random search needs population >= 1 and archive additions >= 0");
}

void RandomSearch::run(EvaluationBudget& budget) {
  const std::size_t genes = batch_.genome_size();
  while (!budget.exhausted()) {
    const std::size_t count = std::min<long>(shared_.population, budget.remaining());
    batch_.genomes.resize(count, genes);
    for (std::size_t i = 0; i < count; ++i) sample_genome(random_, batch_.genomes.row(i), genes);
    budget.evaluate(batch_);
    const std::size_t additions = std::min<std::size_t>(shared_.archive_additions, count);
    for (std::size_t pick : random_.choose(count, additions)) archive_.append(batch_, pick);
  }
}

}  // namespace serene
