#pragma once
// CMA-ME's "optimizing" emitter (Fontaine et al. 2020): a CMA-ES run started
// at an elite of the grid, whose generations go to the grid. How it ranks
// its samples and when it restarts is the CmaMeRanking reading.
#include <optional>
#include <string>
#include <vector>

#include "algorithms/cma_es.hpp"
#include "algorithms/grid_archive.hpp"
#include "algorithms/map_elites_settings.hpp"

namespace serene {

// The samples best first for CMA-ES. fontaine and released: the higher
// reward first. entered_first: the samples that entered the grid (filled an
// empty cell or raised a cell's reward; a tie with the incumbent does not
// count) first, then the others, each group by reward. Equal keys keep the
// sample order.
std::vector<std::size_t> optimizing_ranking(CmaMeRanking ranking, const Insertion* insertions, const double* rewards,
                                            std::size_t count);

class OptimizingEmitter {
 public:
  OptimizingEmitter(std::size_t genome_size, int population, double sigma0, CmaMeRanking ranking);

  // (Re)starts CMA-ES at `genome` with sigma0 and C = I.
  void start(const double* genome);
  // population() genomes, row after row, clipped to the gene limits.
  void ask(Random& random, double* genomes);
  // How the last generation fared, in sample order. Returns why the emitter
  // must restart, or "" to go on: "nothing_entered" (entered_first) or
  // "nothing_stored" (released) before CMA-ES learns from the generation, or
  // a CMA-ES stop after it did (to_string(CmaStop)).
  std::string tell(const Insertion* insertions, const double* rewards);

  int population() const { return population_; }
  const CmaEs& cma_es() const { return *cma_es_; }

 private:
  std::size_t genome_size_;
  int population_;
  double sigma0_;
  CmaMeRanking ranking_;
  std::optional<CmaEs> cma_es_;
};

}  // namespace serene
