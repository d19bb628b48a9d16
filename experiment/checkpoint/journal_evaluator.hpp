#pragma once
// The evaluator of a checkpointed run. It sits between the evaluation budget
// and the task's simulator. While the journal holds batches not yet served
// (a resumed run), it serves their recorded outcomes instead of simulating,
// after checking that the algorithm asks for the very same genomes; past
// the journal's end it simulates and records every batch.
#include <stdexcept>

#include "engine/evaluation.hpp"
#include "experiment/checkpoint/evaluation_journal.hpp"

namespace serene {

// The algorithm asked for other genomes than the journal recorded: the
// checkpoint comes from another run or another build.
struct JournalMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class JournalEvaluator : public BatchEvaluator {
 public:
  // `simulated_seconds` is the simulation time of what `journal` already holds.
  JournalEvaluator(BatchEvaluator& simulator, EvaluationJournal& journal, double simulated_seconds = 0.0);

  const ProblemInfo& problem() const override { return simulator_.problem(); }
  std::vector<std::string> final_state_columns() const override { return simulator_.final_state_columns(); }
  // Throws JournalMismatch if a replayed batch differs in size or genomes.
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

  // True until every journaled batch has been served.
  bool replaying() const { return served_ < journal_.batches(); }
  long replayed_evaluations() const { return replayed_evaluations_; }
  // Time inside the simulator, for the journaled evaluations and the new ones.
  double simulated_seconds() const { return simulated_seconds_; }

 private:
  BatchEvaluator& simulator_;
  EvaluationJournal& journal_;
  std::size_t served_ = 0;
  long replayed_evaluations_ = 0;
  double simulated_seconds_;
};

}  // namespace serene
