#pragma once
// Replay mode (--eval GENOMES.csv --out RESULTS.csv): every genome of a file
// evaluated, and its outcome written, in file order.
#include <cstddef>
#include <string>

#include "engine/evaluation.hpp"

namespace serene {

// Genomes read, evaluated and written at a time: the memory of a replay is
// that of one block (a few MB), whatever the size of the file.
constexpr std::size_t kReplayBlockRows = 4096;

// Replays `genomes_path` into `results_path` a block of `block_rows` genomes
// at a time and returns the number of genomes. The results file appears, by
// a rename, only once every genome is written: on any error it is left as it
// was. Throws BadInputFile for a bad genome file (the first bad row's line),
// NonFiniteValue numbering the genome from 0 in the file, and
// std::runtime_error if the results cannot be written.
std::size_t replay_genome_file(const std::string& genomes_path, BatchEvaluator& evaluator,
                               const std::string& results_path, std::size_t block_rows = kReplayBlockRows);

}  // namespace serene
