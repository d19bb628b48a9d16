// The progress line off a terminal: a line of its own every --progress-every
// seconds, with coverage and the best reward per area; none without the flag
// or with --quiet, and the run files are those of a run without it.
#include <gtest/gtest.h>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

using serene::testing::occurrences;
using serene::testing::Result;
using serene::testing::slurp;
using serene::testing::split;

class ProgressCli : public serene::testing::TaskBinaryTest {
 protected:
  ProgressCli() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}
};

TEST_F(ProgressCli, OffATerminalALineEveryProgressEverySeconds) {
  const std::string flags = " --algo ns --budget 2000 --pop-size 20 --threads 1";
  const Result logged = run(flags + " --progress-every 0.000001 --out " + (dir_ / "logged").string());
  ASSERT_EQ(logged.exit_code, 0) << logged.err;
  const std::vector<std::string> lines = split(logged.err, '\n');
  // A line per batch at this interval (NS: 20 x 5 children a batch), the last at the end.
  EXPECT_GE(lines.size(), 10u) << logged.err;
  EXPECT_EQ(occurrences(logged.err, "\r"), 0u);
  for (const std::string& line : lines) {
    EXPECT_EQ(line.rfind("serene_redarm ns: ", 0), 0u) << line;
    EXPECT_NE(line.find(" evaluations ("), std::string::npos) << line;
    EXPECT_NE(line.find(", coverage 0."), std::string::npos) << line;
    EXPECT_NE(line.find(", best reward per area "), std::string::npos) << line;
  }
  EXPECT_EQ(lines.back().rfind("serene_redarm ns: 2000/2000 evaluations (100.0%)", 0), 0u) << lines.back();

  const Result silent = run(flags + " --out " + (dir_ / "silent").string());
  ASSERT_EQ(silent.exit_code, 0) << silent.err;
  EXPECT_EQ(silent.err, "");
  const Result quiet = run(flags + " --progress-every 0.000001 --quiet --out " + (dir_ / "quiet").string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  for (const char* file : {"metrics.csv", "novelty_archive.csv"})
    EXPECT_EQ(slurp(dir_ / "logged" / file), slurp(dir_ / "silent" / file)) << file;
}

TEST_F(ProgressCli, AnIntervalThatIsNotANumberOfSecondsIsRefused) {
  expect_error("--algo ns --budget 200 --progress-every -1 --out " + (dir_ / "run").string(), "--progress-every");
  expect_error("--eval genomes.csv --progress-every 5 --out " + (dir_ / "out.csv").string(), "--progress-every");
}

}  // namespace
}  // namespace serene
