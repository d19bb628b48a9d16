// Fuzz corpus of the genome CSV reader (--eval): seeded mutations of a valid
// file replay cleanly or stop with one error line (2: a bad file, 1: genes
// whose episode goes non-finite), never crash or hang, and write no results
// when they stop.
#include <gtest/gtest.h>

#include "experiment/files/csv.hpp"
#include "support/fuzz_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::InputMutator;
using serene::testing::printable;
using serene::testing::Result;

constexpr int kCases = 60;
constexpr int kHardmazeGenes = 63;

class FuzzGenomeFile : public serene::testing::FuzzBinaryTest {
 protected:
  FuzzGenomeFile() : FuzzBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}
};

// A header row and three genomes in the search range [-5, 5].
std::string valid_genome_file(InputMutator& random) {
  std::string text;
  for (int g = 0; g < kHardmazeGenes; ++g) text += (g ? ",g" : "g") + std::to_string(g);
  text += '\n';
  for (int row = 0; row < 3; ++row)
    for (int g = 0; g < kHardmazeGenes; ++g)
      text += format_exact(static_cast<double>(random.below(10001)) / 1000 - 5) + (g + 1 < kHardmazeGenes ? "," : "\n");
  return text;
}

TEST_F(FuzzGenomeFile, MutatedFilesReplayOrStopWithOneErrorLine) {
  InputMutator mutator(2021);
  const std::string valid = valid_genome_file(mutator);
  const fs::path results = dir_ / "results.csv";
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    std::string kind;
    const std::string text = mutator.any(valid, kind);
    SCOPED_TRACE("case " + std::to_string(n) + ", " + kind + ": " + printable(text));
    const fs::path input = write_file("genomes.csv", text);
    const Result result =
        run_guarded("--eval " + input.string() + " --episode-steps 20 --threads 1 --out " + results.string());
    if (expect_clean_or_one_error_line(result, {1, 2}))
      EXPECT_FALSE(fs::exists(results));
    else
      EXPECT_EQ(read_csv(results.string()).at(0).fields.at(0), "bd_x");
    fs::remove(results);
  }
}

}  // namespace
}  // namespace serene
