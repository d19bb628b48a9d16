// Fuzz corpus of the PBM map reader (HardMaze's --map): seeded mutations of
// the shipped maze, of its header alone or of the whole file, either replay
// a genome cleanly or are refused with one error line and exit code 2, never
// crash or hang, and write no results when refused.
#include <gtest/gtest.h>

#include "experiment/files/csv.hpp"
#include "support/fuzz_binary_test.hpp"
#include "tasks/hardmaze/maze_map.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::InputMutator;
using serene::testing::printable;
using serene::testing::Result;
using serene::testing::slurp;

constexpr int kCases = 60;

class FuzzPbmMap : public serene::testing::FuzzBinaryTest {
 protected:
  FuzzPbmMap() : FuzzBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}
};

// The header of a P4 PBM: magic, comments, width and height, and the one
// whitespace byte before the raster.
std::size_t header_size(const std::string& pbm) {
  std::size_t at = 2, numbers = 0;
  while (numbers < 2) {
    if (pbm[at] == '#') at = pbm.find('\n', at);
    if (std::isdigit(static_cast<unsigned char>(pbm[at]))) {
      while (std::isdigit(static_cast<unsigned char>(pbm[at]))) ++at;
      ++numbers;
    } else {
      ++at;
    }
  }
  return at + 1;
}

TEST_F(FuzzPbmMap, MutatedMapsReplayOrAreRefusedWithOneErrorLine) {
  InputMutator mutator(1973);
  const std::string valid = slurp(hardmaze::default_map_path());
  const std::size_t header = header_size(valid);
  ASSERT_EQ(valid.size() - header, 200u * 200 / 8);  // a 200 x 200 raster follows the header
  std::string genome;
  for (int g = 0; g < 63; ++g) genome += (g ? "," : "") + format_exact(static_cast<double>(mutator.below(2001)) / 1000 - 1);
  const fs::path genomes = write_file("genome.csv", genome + "\n");
  const fs::path results = dir_ / "results.csv";
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    // Half the cases damage the header alone: a random byte of the whole
    // file mostly lands in the raster, which any bytes fill validly.
    std::string kind;
    const bool header_only = mutator.below(2) == 0;
    const std::string map = header_only ? mutator.any(valid.substr(0, header), kind) + valid.substr(header)
                                        : mutator.any(valid, kind);
    SCOPED_TRACE("case " + std::to_string(n) + ", " + kind + (header_only ? " (header): " : ": ") +
                 printable(map.substr(0, 120)));
    const fs::path map_path = write_file("maze.pbm", map);
    const Result result = run_guarded("--map " + map_path.string() + " --eval " + genomes.string() +
                                      " --episode-steps 100 --threads 1 --out " + results.string());
    if (expect_clean_or_one_error_line(result, {2}))
      EXPECT_FALSE(fs::exists(results));
    else
      EXPECT_EQ(read_csv(results.string()).size(), 2u);
    fs::remove(results);
  }
}

}  // namespace
}  // namespace serene
