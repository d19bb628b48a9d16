#pragma once
// The MPI protocol of a spread batch (built only with MPI). Rank 0 broadcasts
// a header (evaluate or stop, rows, genome size, final-state columns),
// scatters the genome block in consecutive slices (slice_rows), every rank
// evaluates its slice, and rank 0 gathers the outcomes back in row order.
// A rank whose evaluation fails still takes part in the gather, then sends
// its message, so rank 0 stops the run with it instead of waiting forever.
#include <cstddef>
#include <string>

#include "engine/evaluation.hpp"
#include "experiment/mpi/batch_split.hpp"

namespace serene {

// Rank 0's view: a BatchEvaluator that spreads the batches `mode` picks over
// every rank of MPI_COMM_WORLD, evaluating its own slice (and every batch
// kept local) with `local`.
class SpreadEvaluator : public BatchEvaluator {
 public:
  SpreadEvaluator(BatchEvaluator& local, int ranks, SpreadMode mode);
  const ProblemInfo& problem() const override { return local_.problem(); }
  std::vector<std::string> final_state_columns() const override { return local_.final_state_columns(); }
  // Throws std::runtime_error naming the rank if any rank's slice failed.
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  BatchEvaluator& local_;
  int ranks_;
  SpreadMode mode_;
  SpreadRule rule_;

  bool worth_spreading(std::size_t rows) const;
  void spread(const GenomeMatrix& genomes, Evaluations& out);
};

// A worker's loop: evaluates its slice of every batch until rank 0 sends
// stop. local may be null, then every slice fails with setup_error.
void serve_spread_batches(BatchEvaluator* local, const std::string& setup_error, int rank, int ranks);

// Rank 0: the stop that ends every worker's loop.
void stop_spread_workers();

}  // namespace serene
