// Fuzz corpus of the ant's MJCF reader (--model): seeded mutations of the
// shipped model replay a genome cleanly or stop with one error line (2: a
// model MuJoCo refuses or of the wrong shape, 1: an episode that goes
// non-finite), never crash or hang, and write no results when they stop.
#include <gtest/gtest.h>

#include "experiment/files/csv.hpp"
#include "support/fuzz_binary_test.hpp"
#include "tasks/antmaze/ant_model.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::InputMutator;
using serene::testing::printable;
using serene::testing::Result;
using serene::testing::slurp;

constexpr int kCases = 30;
constexpr int kAntGenes = 574;

class FuzzAntModel : public serene::testing::FuzzBinaryTest {
 protected:
  FuzzAntModel() : FuzzBinaryTest(SERENE_ANTMAZE_BINARY, "serene_antmaze") {}
};

TEST_F(FuzzAntModel, MutatedModelsReplayOrStopWithOneErrorLine) {
  InputMutator mutator(1998);
  const std::string valid = slurp(antmaze::default_model_path());
  std::string genome;
  for (int g = 0; g < kAntGenes; ++g)
    genome += (g ? "," : "") + format_exact(static_cast<double>(mutator.below(2001)) / 1000 - 1);
  const fs::path genomes = write_file("genome.csv", genome + "\n");
  const fs::path results = dir_ / "results.csv";
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    std::string kind;
    const std::string model = mutator.any(valid, kind);
    SCOPED_TRACE("case " + std::to_string(n) + ", " + kind);
    const fs::path model_path = write_file("ant.xml", model);
    const Result result = run_guarded("--model " + model_path.string() + " --eval " + genomes.string() +
                                      " --episode-steps 5 --reset-noise off --threads 1 --out " + results.string());
    if (expect_clean_or_one_error_line(result, {1, 2}))
      EXPECT_FALSE(fs::exists(results));
    else
      EXPECT_EQ(read_csv(results.string()).size(), 2u);
    fs::remove(results);
  }
}

}  // namespace
}  // namespace serene
