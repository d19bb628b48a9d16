// serene_hardmaze as a researcher runs it: replay of the golden genomes with
// the final world pose, a short run of each algorithm, a bad map.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "support/golden_csv.hpp"
#include "support/task_binary_test.hpp"
#include "experiment/files/csv.hpp"

namespace serene {
namespace {

using serene::testing::csv_header;
using serene::testing::slurp;

class HardmazeBinary : public serene::testing::TaskBinaryTest {
 protected:
  HardmazeBinary() : TaskBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}
};

TEST_F(HardmazeBinary, ReplayWritesTheFinalWorldPose) {
  const auto golden = serene::testing::read_golden("hardmaze_golden.csv");
  const GenomeMatrix genomes = golden.genomes();
  const auto input = write_file("genomes.csv", serene::testing::genome_rows_text(genomes));  // no header row
  const auto output = dir_ / "replay.csv";
  const auto result = run("--eval " + input.string() + " --threads 2 --out " + output.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<CsvRow> rows = read_csv(output.string());
  ASSERT_EQ(rows.size(), genomes.rows() + 1);
  EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"bd_x", "bd_y", "reward", "area", "x", "y", "theta"}));
  for (std::size_t r = 0; r < genomes.rows(); ++r) {
    const auto& f = rows[r + 1].fields;
    EXPECT_EQ(static_cast<float>(std::stod(f[4])), static_cast<float>(golden.number(r, "x")));
    EXPECT_EQ(static_cast<float>(std::stod(f[5])), static_cast<float>(golden.number(r, "y")));
    EXPECT_EQ(static_cast<float>(std::stod(f[6])), static_cast<float>(golden.number(r, "theta")));
    EXPECT_EQ(std::stod(f[3]), golden.number(r, "area"));
  }
}

TEST_F(HardmazeBinary, EveryAlgorithmRunsAShortExperiment) {
  for (const std::string algo : {"ns", "rnd"}) {
    const auto out = dir_ / algo;
    const auto result = run("--algo " + algo + " --budget 300 --episode-steps 300 --seed 2 --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["evaluations"], 300);
    EXPECT_EQ(summary["task"], "hardmaze");
    const auto config = nlohmann::json::parse(slurp(out / "config.json"));
    EXPECT_EQ(config["problem"]["genome_size"], 63);
    EXPECT_EQ(config["episode_steps"], 300);
    EXPECT_NE(csv_header(slurp(out / "novelty_archive.csv")).find("g62,bd_x,bd_y"), std::string::npos);
  }
}

// Finite genes far outside the search range (docs/spec.md §1 clips to
// [-5, 5]) overflow the controller to NaN; that once reached the map as a
// pixel index and crashed. Now the episode stops with one line naming the row.
TEST_F(HardmazeBinary, AnOverflowingGenomeStopsWithAOneLineError) {
  std::string huge, small;
  for (int g = 0; g < 63; ++g) {
    huge += std::string(g ? "," : "") + (g % 2 ? "1e307" : "-1e307");
    small += std::string(g ? "," : "") + "0.1";
  }
  const auto input = write_file("genomes.csv", small + "\n" + huge + "\n");
  const auto output = dir_ / "replay.csv";
  const auto result = run("--eval " + input.string() + " --out " + output.string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err, "serene_hardmaze: error: hardmaze: non-finite action for genome 1\n");
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST_F(HardmazeBinary, ABadMapIsAOneLineError) {
  const auto not_a_map = write_file("maze.pbm", "P1\n8 8\n");
  expect_error("--map " + not_a_map.string() + " --budget 10 --out " + (dir_ / "run").string(), "P4");
  expect_error("--map " + (dir_ / "missing.pbm").string() + " --budget 10 --out " + (dir_ / "run").string(),
               "cannot read map");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

}  // namespace
}  // namespace serene
