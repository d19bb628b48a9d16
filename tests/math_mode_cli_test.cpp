// --math on the task binaries: exact by default and then absent from
// config.json (an exact run's files are those of a build without the flag),
// fast recorded there, deterministic over threads (other results than exact
// on the arm); a bad value refused with one error line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;

// `count` rows of `genes` N(0, 1) genes, 17 digits each.
std::string random_genomes(int count, int genes) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> gene(0.0, 1.0);
  std::string text;
  char cell[32];
  for (int row = 0; row < count; ++row)
    for (int g = 0; g < genes; ++g) {
      std::snprintf(cell, sizeof cell, "%.17g", gene(rng));
      text += cell;
      text += g + 1 < genes ? ',' : '\n';
    }
  return text;
}

struct TaskCase {
  const char* binary;
  const char* program;
  int genes;
  // Whether 24 random genomes show the other math in their outcomes: the
  // arm's do (doubles throughout); HardMaze's floats and Curling's float
  // observations round the ulps away in most episodes (bench/README.md).
  bool outcomes_differ;
};

class MathModeBinary : public serene::testing::TaskBinaryTest, public ::testing::WithParamInterface<TaskCase> {
 protected:
  MathModeBinary() : TaskBinaryTest(GetParam().binary, GetParam().program) {}

  std::string replay(const fs::path& genomes, const std::string& flags, const std::string& name) {
    const fs::path out = dir_ / name;
    const Result result = run("--eval " + genomes.string() + " --quiet --out " + out.string() + " " + flags);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return slurp(out);
  }
};

TEST_P(MathModeBinary, FastReplaysAreThreadIndependentAndDifferFromExact) {
  const fs::path genomes = write_file("genomes.csv", random_genomes(24, GetParam().genes));
  const std::string exact = replay(genomes, "--threads 2", "exact.csv");
  EXPECT_EQ(replay(genomes, "--threads 1 --math exact", "exact1.csv"), exact);
  const std::string fast = replay(genomes, "--threads 1 --math fast", "fast1.csv");
  EXPECT_EQ(replay(genomes, "--threads 2 --math fast", "fast2.csv"), fast);
  if (GetParam().outcomes_differ) {
    EXPECT_NE(fast, exact);
  }
}

TEST_P(MathModeBinary, ConfigJsonRecordsOnlyTheFastMode) {
  const auto config_of = [&](const std::string& flags, const std::string& name) {
    const fs::path out = dir_ / name;
    const Result result = run("--algo rnd --budget 20 --episode-steps 20 --quiet --out " + out.string() + " " + flags);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(slurp(out / "config.json"));
  };
  EXPECT_FALSE(config_of("", "default").contains("math"));
  EXPECT_EQ(config_of("--math exact", "exact"), config_of("", "default2"));
  EXPECT_EQ(config_of("--math fast", "fast").at("math"), "fast");
}

TEST_P(MathModeBinary, RefusesAnUnknownMode) {
  expect_error("--eval x.csv --out y.csv --math slow", "--math");
  expect_error("--eval x.csv --out y.csv --math", "--math");
}

INSTANTIATE_TEST_SUITE_P(Tasks, MathModeBinary,
                         ::testing::Values(TaskCase{SERENE_REDARM_BINARY, "serene_redarm", 228, true},
                                           TaskCase{SERENE_HARDMAZE_BINARY, "serene_hardmaze", 63, false},
                                           TaskCase{SERENE_CURLING_BINARY, "serene_curling", 94, false}));

}  // namespace
}  // namespace serene
