#pragma once
// Random search (docs/spec.md §4): every generation evaluates fresh N(0, 1) genomes.
// Like NS, it stores N_Q uniformly drawn policies of each generation in its
// archive, so both return an archive of the same kind.
#include "algorithms/algorithm.hpp"
#include "engine/random.hpp"

namespace serene {

class RandomSearch : public Algorithm {
 public:
  RandomSearch(const AlgorithmSettings& shared, std::size_t genome_size);

  void run(EvaluationBudget& budget) override;
  std::vector<NamedArchive> archives() const override { return {{"novelty_archive", &archive_}}; }
  const PolicySet& archive() const { return archive_; }

 private:
  AlgorithmSettings shared_;
  Random random_;
  PolicySet batch_;
  PolicySet archive_;
};

}  // namespace serene
