#include "experiment/run/replay.hpp"

#include "experiment/files/atomic_file.hpp"
#include "experiment/files/genome_file.hpp"
#include "experiment/output/run_files.hpp"

namespace serene {

std::size_t replay_genome_file(const std::string& genomes_path, BatchEvaluator& evaluator,
                               const std::string& results_path, std::size_t block_rows) {
  GenomeFileReader genomes(genomes_path, evaluator.problem().genome_size);
  AtomicFileWriter results_file(results_path);
  results_file.write(replay_csv_header(evaluator.problem().bd_dims(), evaluator.final_state_columns()));
  GenomeMatrix block;
  Evaluations results;
  std::size_t replayed = 0;
  while (genomes.read_block(block_rows, block)) {
    try {
      evaluator.evaluate(block, results);
    } catch (const NonFiniteValue& error) {
      throw error.renumbered(replayed);
    }
    results_file.write(replay_csv_rows(results));
    replayed += block.rows();
  }
  results_file.commit();
  return replayed;
}

}  // namespace serene
