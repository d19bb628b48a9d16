#include "experiment/checkpoint/evaluation_journal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "experiment/files/csv.hpp"
#include "experiment/files/hash64.hpp"

namespace serene {

std::uint64_t hash_genomes(const GenomeMatrix& genomes) {
  Hash64 hash;
  const double* genes = genomes.data();
  for (std::size_t g = 0; g < genomes.rows() * genomes.genome_size(); ++g) {
    std::uint64_t bits;
    std::memcpy(&bits, &genes[g], sizeof bits);
    hash.add(bits);
  }
  return hash.value();
}

void EvaluationJournal::append(std::uint64_t genome_hash, const Evaluations& outcomes) {
  if (batches_.empty())
    bd_dims_ = outcomes.bd_dims;
  else if (outcomes.bd_dims != bd_dims_)
    throw std::logic_error("journal: a batch's BDs have other dimensions than the earlier batches'");
  batches_.push_back({outcomes.size(), genome_hash});
  first_.push_back(reward_.size());
  bd_.insert(bd_.end(), outcomes.bd.begin(), outcomes.bd.end());
  reward_.insert(reward_.end(), outcomes.reward.begin(), outcomes.reward.end());
  area_.insert(area_.end(), outcomes.area.begin(), outcomes.area.end());
}

void EvaluationJournal::copy_outcomes(std::size_t b, Evaluations& out) const {
  const std::size_t first = first_[b], size = batches_[b].size;
  out.bd_dims = bd_dims_;
  out.resize(size, 0);
  std::copy_n(bd_.begin() + bd_dims_ * first, bd_dims_ * size, out.bd.begin());
  std::copy_n(reward_.begin() + first, size, out.reward.begin());
  std::copy_n(area_.begin() + first, size, out.area.begin());
}

bool EvaluationJournal::operator==(const EvaluationJournal& other) const {
  if (batches_.size() != other.batches_.size() || bd_dims_ != other.bd_dims_) return false;
  for (std::size_t b = 0; b < batches_.size(); ++b)
    if (batches_[b].size != other.batches_[b].size || batches_[b].genome_hash != other.batches_[b].genome_hash)
      return false;
  // Bitwise, so that the comparison is exact for every double.
  const auto same_bytes = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
  };
  return same_bytes(bd_, other.bd_) && same_bytes(reward_, other.reward_) && same_bytes(area_, other.area_);
}

void check_journal_outcomes(const EvaluationJournal& journal, const ProblemInfo& problem, long budget) {
  const auto refuse = [](const std::string& what) { throw std::invalid_argument(what); };
  if (journal.evaluations() > budget)
    refuse("it journals " + std::to_string(journal.evaluations()) + " evaluations, more than the budget of " +
           std::to_string(budget));
  for (std::size_t b = 0; b < journal.batches(); ++b)
    if (journal.batch(b).size == 0) refuse("batch " + std::to_string(b) + " is empty");
  for (std::size_t i = 0; i < journal.reward().size(); ++i) {
    const std::string evaluation = "evaluation " + std::to_string(i) + " has ";
    const int area = journal.area()[i];
    const double reward = journal.reward()[i];
    const auto bd = journal.bd().begin() + journal.bd_dims() * i;
    if (!std::all_of(bd, bd + journal.bd_dims(), [](double x) { return std::isfinite(x); }))
      refuse(evaluation + "a non-finite BD");
    if (area < -1 || area >= problem.reward_areas)
      refuse(evaluation + "area " + std::to_string(area) + "; this task has " + std::to_string(problem.reward_areas) +
             " reward areas (-1: none)");
    if (!is_possible_reward(reward, area))
      refuse(evaluation + "reward " + format_exact(reward) + " in area " + std::to_string(area));
  }
}

}  // namespace serene
