#pragma once
// The outcomes of every batch a run has evaluated, in order, each with a hash
// of its genomes. Every algorithm is a deterministic function of its seed,
// its settings and these outcomes, so the journal is the run's whole state: a
// resumed run replays it through a freshly built algorithm.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/evaluation.hpp"
#include "engine/genome_matrix.hpp"

namespace serene {

// 64-bit hash of a batch's genes (their bit patterns, so -0.0 != 0.0).
std::uint64_t hash_genomes(const GenomeMatrix& genomes);

class EvaluationJournal {
 public:
  struct Batch {
    std::size_t size = 0;
    std::uint64_t genome_hash = 0;
  };

  // Records a batch: its size and genome hash, and bd, reward and area of each
  // genome (the final state is not needed by any algorithm). Every batch has
  // the first one's bd_dims; throws std::logic_error otherwise.
  void append(std::uint64_t genome_hash, const Evaluations& outcomes);
  std::size_t batches() const { return batches_.size(); }
  const Batch& batch(std::size_t b) const { return batches_[b]; }
  long evaluations() const { return static_cast<long>(reward_.size()); }
  std::size_t bd_dims() const { return bd_dims_; }
  // The outcomes of batch b, into out (without final-state columns).
  void copy_outcomes(std::size_t b, Evaluations& out) const;

  // Flat per-evaluation outcomes, for the checkpoint file.
  const std::vector<double>& bd() const { return bd_; }
  const std::vector<double>& reward() const { return reward_; }
  const std::vector<int>& area() const { return area_; }

  bool operator==(const EvaluationJournal& other) const;

 private:
  std::vector<Batch> batches_;
  std::vector<std::size_t> first_;  // index of each batch's first evaluation
  std::size_t bd_dims_ = 2;
  std::vector<double> bd_;          // bd_dims_ per evaluation
  std::vector<double> reward_;
  std::vector<int> area_;
};

// Refuses a journal (read from a checkpoint) that no run of `problem` within
// `budget` evaluations could have recorded: more evaluations than the budget,
// an empty batch, or an outcome a live evaluation never gives (a non-finite
// BD, an area outside -1..areas-1, a reward outside [0, 1] or not 0 outside
// every area, engine/reward_areas.hpp). The algorithms and the metrics index
// by area and trust these values. Throws std::invalid_argument naming the
// first bad batch or evaluation.
void check_journal_outcomes(const EvaluationJournal& journal, const ProblemInfo& problem, long budget);

}  // namespace serene
