// One run over 2 MPI ranks (built only with MPI): the same binary and flags
// under mpirun must write the very files of a single-process run, stop
// cleanly on a usage error, and stop with one clear line when a rank fails
// or dies. Runs on one machine: as root Open MPI needs --allow-run-as-root,
// and 2 ranks on 2 cores --oversubscribe.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/mpi_launch.hpp"
#include "support/same_results.hpp"
#include "support/task_binary_test.hpp"
#include "support/thread_identity.hpp"
#include "experiment/files/csv.hpp"

namespace serene {
namespace {

using serene::testing::error_lines;
using serene::testing::Result;
using serene::testing::slurp;
namespace fs = std::filesystem;

class SpreadRun : public serene::testing::TaskBinaryTest {
 protected:
  SpreadRun() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}

  Result two_ranks(const std::string& binary, const std::string& arguments) const {
    return run_command(serene::testing::two_ranks(binary + " " + arguments));
  }

  // Runs `arguments` once in one process on 2 threads and once over 2 ranks
  // of 1 thread, and expects the same run folder.
  void expect_same_run(const std::string& binary, const std::string& name, const std::string& arguments) const {
    SCOPED_TRACE(name + ": " + arguments);
    const fs::path single = dir_ / (name + "_single"), spread = dir_ / (name + "_spread");
    const Result one = run_command(binary + " " + arguments + " --threads 2 --out " + single.string());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const Result two = two_ranks(binary, arguments + " --threads 1 --out " + spread.string());
    ASSERT_EQ(two.exit_code, 0) << two.err;
    serene::testing::expect_same_run_folder(spread, single);
    const auto config = nlohmann::json::parse(slurp(spread / "config.json"));
    EXPECT_EQ(config["ranks"], 2);
    EXPECT_EQ(config["threads"], 1);
  }
};

TEST_F(SpreadRun, TwoRanksWriteTheFilesOfOneProcessOnTheArm) {
  // NS's generations (100, then 200: about 20 ms) are spread, SERENE's
  // emitter steps (12 arms, about 1 ms) stay on rank 0, and so does NS's last
  // batch, cut to 1 genome by the budget.
  expect_same_run(SERENE_REDARM_BINARY, "ns", "--algo ns --budget 1501 --seed 4");
  expect_same_run(SERENE_REDARM_BINARY, "serene", "--algo serene --budget 5000 --seed 1");
  const auto emitters = read_csv((dir_ / "serene_spread" / "emitters.csv").string());
  EXPECT_GT(emitters.size(), 1u) << "the run should have started emitters";
}

TEST_F(SpreadRun, TwoRanksWriteTheFilesOfOneProcessOnHardmaze) {
  expect_same_run(SERENE_HARDMAZE_BINARY, "ns", "--algo ns --budget 700 --episode-steps 400 --seed 2");
  expect_same_run(SERENE_HARDMAZE_BINARY, "serene", "--algo serene --budget 1200 --episode-steps 400 --seed 3 --chunk-size 300");
}

TEST_F(SpreadRun, ReplayOverTwoRanksWritesTheSameResults) {
  // 51 rows: uneven slices (26 + 25), every final-state column gathered.
  const GenomeMatrix genomes = serene::testing::normal_genomes(51, 63, 7);
  std::ostringstream text;
  for (std::size_t r = 0; r < genomes.rows(); ++r)
    for (std::size_t g = 0; g < genomes.genome_size(); ++g)
      text << format_exact(genomes.row(r)[g]) << (g + 1 < genomes.genome_size() ? ',' : '\n');
  const fs::path input = write_file("genomes.csv", text.str());
  const std::string replay = " --eval " + input.string() + " --episode-steps 300 --out ";
  const fs::path single = dir_ / "single.csv", spread = dir_ / "spread.csv";
  const Result one = run_command(std::string(SERENE_HARDMAZE_BINARY) + replay + single.string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const Result two = two_ranks(SERENE_HARDMAZE_BINARY, "--threads 1" + replay + spread.string());
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(slurp(single), slurp(spread));
  EXPECT_EQ(read_csv(spread.string()).size(), 52u);
}

TEST_F(SpreadRun, AUsageErrorStopsEveryRankWithOneLine) {
  // Found by every rank alike (a bad flag), and by rank 0 alone (its --out).
  const fs::path earlier = dir_ / "earlier";
  fs::create_directories(earlier);
  std::ofstream(earlier / "metrics.csv") << "precious\n";
  for (const std::string& arguments : {"--budget 0 --out " + (dir_ / "new").string(), "--budget 200 --out " + earlier.string()}) {
    SCOPED_TRACE(arguments);
    const Result result = two_ranks(SERENE_REDARM_BINARY, arguments);
    EXPECT_NE(result.exit_code, 0);
    const auto lines = error_lines(result.err, "serene_redarm");
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("serene_redarm: error: ", 0), 0u);
  }
  EXPECT_EQ(slurp(earlier / "metrics.csv"), "precious\n");
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

TEST_F(SpreadRun, AWorkerThatCannotSetUpStopsTheRunWithItsReason) {
  // Open MPI's MPMD syntax gives rank 1 a map that does not exist.
  const fs::path out = dir_ / "run";
  const std::string common = " --algo ns --budget 600 --episode-steps 50 --threads 1 --out " + out.string();
  const Result result = run_command(std::string(SERENE_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 1 " +
                                    SERENE_HARDMAZE_BINARY + common + " : -n 1 " + SERENE_HARDMAZE_BINARY + common +
                                    " --map " + (dir_ / "missing.pbm").string());
  EXPECT_EQ(result.exit_code, 1);
  const auto lines = error_lines(result.err, "serene_hardmaze");
  ASSERT_EQ(lines.size(), 1u) << result.err;
  EXPECT_EQ(lines[0].rfind("serene_hardmaze: error: rank 1: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("missing.pbm"), std::string::npos) << lines[0];
  EXPECT_NO_THROW(nlohmann::json::parse(slurp(out / "config.json")));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(SpreadRun, AKilledWorkerStopsTheRunAndLeavesItsFilesValid) {
  // Kills rank 1 a second after the run has written config.json.
  const fs::path out = dir_ / "run";
  const std::string launch = serene::testing::two_ranks(
      std::string(SERENE_HARDMAZE_BINARY) + " --algo ns --budget 1000000 --threads 1 --metrics-every 100 --out " +
      out.string());
  const fs::path script =
      write_file("kill_worker.sh", serene::testing::stop_when_ready_script(launch, out / "config.json", "KILL", 1, 1.0));
  const Result result = run_command("bash " + script.string());
  EXPECT_NE(result.exit_code, 0);
  const auto lines = error_lines(result.err, "serene_hardmaze");
  ASSERT_EQ(lines.size(), 1u) << result.err;
  EXPECT_NE(lines[0].find("stopped by the MPI launcher"), std::string::npos) << lines[0];
  EXPECT_NO_THROW(nlohmann::json::parse(slurp(out / "config.json")));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

}  // namespace
}  // namespace serene
