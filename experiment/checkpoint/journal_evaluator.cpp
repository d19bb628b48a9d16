#include "experiment/checkpoint/journal_evaluator.hpp"

#include <chrono>
#include <string>

namespace serene {

JournalEvaluator::JournalEvaluator(BatchEvaluator& simulator, EvaluationJournal& journal, double simulated_seconds)
    : simulator_(simulator), journal_(journal), simulated_seconds_(simulated_seconds) {}

void JournalEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  const std::uint64_t genome_hash = hash_genomes(genomes);
  if (replaying()) {
    const EvaluationJournal::Batch& recorded = journal_.batch(served_);
    if (recorded.size != genomes.rows() || recorded.genome_hash != genome_hash)
      throw JournalMismatch("checkpoint does not match this run/build: batch " + std::to_string(served_) + " (after " +
                            std::to_string(replayed_evaluations_) + " evaluations) asks for " +
                            (recorded.size != genomes.rows()
                                 ? std::to_string(genomes.rows()) + " genomes where the checkpoint has " +
                                       std::to_string(recorded.size)
                                 : std::string("other genomes than the checkpoint's")));
    journal_.copy_outcomes(served_++, out);
    replayed_evaluations_ += static_cast<long>(recorded.size);
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  simulator_.evaluate(genomes, out);
  simulated_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  journal_.append(genome_hash, out);
  ++served_;
}

}  // namespace serene
