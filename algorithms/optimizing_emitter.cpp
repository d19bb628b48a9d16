#include "algorithms/optimizing_emitter.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "algorithms/genome_ops.hpp"

namespace serene {

namespace {

bool entered(Insertion insertion) { return insertion == Insertion::new_cell || insertion == Insertion::improved; }
// What the released code, inserting samples one by one, would have stored.
bool stored(Insertion insertion) { return insertion != Insertion::rejected; }

// The stops each reading restarts on (docs/spec.md §4). Fontaine's emitter
// restarts on CMA-ES's own stops, flat fitness among them, so a generation
// of equal rewards (all 0 far from any reward) restarts it. The released
// code checks no CMA-ES stop at all; of them we keep the numerical guards,
// which do not read the rewards. entered_first keeps the tutorial's stops.
CmaFitnessStops fitness_stops(CmaMeRanking ranking) {
  switch (ranking) {
    case CmaMeRanking::fontaine: return {true, true};
    case CmaMeRanking::released: return {false, false};
    case CmaMeRanking::entered_first: return {true, false};
  }
  throw std::invalid_argument("unknown CMA-ME ranking");
}

}  // namespace

std::vector<std::size_t> optimizing_ranking(CmaMeRanking ranking, const Insertion* insertions, const double* rewards,
                                            std::size_t count) {
  const bool entered_first = ranking == CmaMeRanking::entered_first;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (entered_first && entered(insertions[a]) != entered(insertions[b])) return entered(insertions[a]);
    return rewards[a] > rewards[b];
  });
  return order;
}

OptimizingEmitter::OptimizingEmitter(std::size_t genome_size, int population, double sigma0, CmaMeRanking ranking)
    : genome_size_(genome_size), population_(population), sigma0_(sigma0), ranking_(ranking) {
  if (population < 2) throw std::invalid_argument("an optimizing emitter needs a population of at least 2");
  if (!(sigma0 > 0)) throw std::invalid_argument("an optimizing emitter needs a positive sigma0");
}

void OptimizingEmitter::start(const double* genome) {
  cma_es_.emplace(genome, genome_size_, sigma0_, population_, kGeneLimit, fitness_stops(ranking_));
}

void OptimizingEmitter::ask(Random& random, double* genomes) {
  if (!cma_es_) throw std::logic_error("an optimizing emitter must start before it asks");
  cma_es_->ask(random, genomes);
}

std::string OptimizingEmitter::tell(const Insertion* insertions, const double* rewards) {
  const std::size_t count = static_cast<std::size_t>(population_);
  if (ranking_ == CmaMeRanking::entered_first && std::none_of(insertions, insertions + count, entered))
    return "nothing_entered";
  if (ranking_ == CmaMeRanking::released && std::none_of(insertions, insertions + count, stored))
    return "nothing_stored";
  cma_es_->tell(optimizing_ranking(ranking_, insertions, rewards, count),
                std::vector<double>(rewards, rewards + count));
  const CmaStop stop = cma_es_->stop();
  return stop == CmaStop::none ? "" : to_string(stop);
}

}  // namespace serene
