#include "algorithms/policy_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace serene {

void PolicySet::append(const PolicySet& from, std::size_t i) {
  if (size() == 0)
    outcomes.bd_dims = from.outcomes.bd_dims;
  else if (outcomes.bd_dims != from.outcomes.bd_dims)
    throw std::logic_error("appending a policy whose BD has other dimensions than the set's");
  genomes.append_row(from.genomes.row(i));
  outcomes.bd.insert(outcomes.bd.end(), from.bd(i), from.bd(i) + from.outcomes.bd_dims);
  outcomes.reward.push_back(from.outcomes.reward[i]);
  outcomes.area.push_back(from.outcomes.area[i]);
  evaluation.push_back(from.evaluation[i]);
}

void PolicySet::replace(std::size_t slot, const PolicySet& from, std::size_t i) {
  std::copy(from.genomes.row(i), from.genomes.row(i) + genome_size(), genomes.row(slot));
  std::copy(from.bd(i), from.bd(i) + outcomes.bd_dims, outcomes.bd_of(slot));
  outcomes.reward[slot] = from.outcomes.reward[i];
  outcomes.area[slot] = from.outcomes.area[i];
  evaluation[slot] = from.evaluation[i];
}

void PolicySet::clear() {
  genomes.clear();
  outcomes.resize(0, 0);
  evaluation.clear();
}

}  // namespace serene
