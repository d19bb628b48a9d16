#pragma once
// Policies side by side in contiguous storage: genomes, BDs, rewards, areas
// and the index of the evaluation that produced each. Populations, offspring
// and archives are all PolicySets.
#include <cstddef>
#include <vector>

#include "engine/evaluation.hpp"

namespace serene {

struct PolicySet {
  GenomeMatrix genomes;            // N x P
  Evaluations outcomes;            // bd (N x bd_dims), reward, area
  std::vector<long> evaluation;    // N, 0-based global evaluation index

  explicit PolicySet(std::size_t genome_size = 0) { genomes.resize(0, genome_size); }

  std::size_t size() const { return evaluation.size(); }
  std::size_t genome_size() const { return genomes.genome_size(); }
  std::size_t bd_dims() const { return outcomes.bd_dims; }
  const double* bd(std::size_t i) const { return outcomes.bd_of(i); }

  // Appends policy i of `from`; an empty set takes `from`'s bd_dims.
  void append(const PolicySet& from, std::size_t i);
  // Overwrites policy `slot` with policy i of `from`.
  void replace(std::size_t slot, const PolicySet& from, std::size_t i);
  void clear();
};

}  // namespace serene
