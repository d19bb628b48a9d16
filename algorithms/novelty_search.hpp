#pragma once
// Novelty Search (docs/spec.md §4): a (mu + lambda) loop that keeps the most novel
// of parents and offspring, with an unbounded novelty archive fed N_Q
// uniformly drawn offspring per generation.
#include "algorithms/algorithm.hpp"
#include "engine/random.hpp"

namespace serene {

class NoveltySearch : public Algorithm {
 public:
  NoveltySearch(const AlgorithmSettings& shared, std::size_t genome_size);

  void run(EvaluationBudget& budget) override;
  std::vector<NamedArchive> archives() const override { return {{"novelty_archive", &archive_}}; }

  // Evaluates the random initial population (as much of it as the budget allows).
  void initialize(EvaluationBudget& budget);
  // One generation: offspring (truncated to the remaining budget), novelty of
  // parents + offspring against them and the archive, survivor selection,
  // archive additions.
  void step(EvaluationBudget& budget);

  // For an algorithm built around NS (SERENE); a plain NS run sets nothing.
  // Policies that also count in the reference set (SERENE: the reward archive).
  void set_extra_reference(const PolicySet* extra) { extra_reference_ = extra; }
  // BDs of the reference set: population, offspring, archive, extra reference.
  void gather_reference_bds(std::vector<double>& bds) const;
  void add_to_archive(const PolicySet& from, std::size_t i) { archive_.append(from, i); }
  // The run's single random source, for an algorithm built around this NS.
  Random& random() { return random_; }

  const PolicySet& population() const { return population_; }
  const PolicySet& offspring() const { return offspring_; }
  // The population offspring() were made from (empty before the first step).
  const PolicySet& parents() const { return parents_; }
  const PolicySet& archive() const { return archive_; }
  // Novelty of each survivor at its selection.
  const std::vector<double>& population_novelty() const { return population_novelty_; }

 protected:
  // Survivor selection of step(): `count` indices into parents + offspring
  // (parents first, as in `novelty`), in the order of the next population.
  // NS keeps the most novel; NSGA-II overrides it.
  virtual std::vector<std::size_t> select_survivors(const std::vector<double>& novelty, std::size_t count) const;

 private:
  AlgorithmSettings shared_;
  Random random_;
  PolicySet population_;
  PolicySet offspring_;
  PolicySet parents_;
  PolicySet archive_;
  std::vector<double> population_novelty_;
  const PolicySet* extra_reference_ = nullptr;
  std::vector<double> reference_bds_;  // scratch
};

}  // namespace serene
