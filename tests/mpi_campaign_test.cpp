// serene_campaign over 2 MPI ranks (built only with MPI): each rank runs its
// share of the grid whole, so the run folders are those of the single-process
// campaign byte for byte, and the skip and resume rules hold whatever the
// rank count of the earlier invocation. A bad command stops every rank with
// one line, a failed run stops only its rank's share, and a killed rank stops
// the campaign, which any rank count then finishes.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <utility>
#include <vector>

#include "support/folder_snapshot.hpp"
#include "support/mpi_launch.hpp"
#include "support/same_results.hpp"
#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::error_lines;
using serene::testing::folder_contents;
using serene::testing::folder_snapshot;
using serene::testing::occurrences;
using serene::testing::Result;
using serene::testing::slurp;

// 2 algorithms x 2 seeds on the arm and, cheaply, on HardMaze: 8 runs.
const std::string kTwoTasks = "--tasks redarm,hardmaze --algos serene,ns --seeds 1-2 --budget redarm=2000,hardmaze=200";
// 4 checkpointed arm runs, long enough to be stopped midway.
const std::string kCheckpointed = "--tasks redarm --algos ns,rnd --seeds 1-2 --budget 2000 --checkpoint-every 500";

class CampaignOverRanks : public serene::testing::TaskBinaryTest {
 protected:
  CampaignOverRanks() : TaskBinaryTest(SERENE_CAMPAIGN_BINARY, "serene_campaign") {}

  fs::path folder(const std::string& name) const { return dir_ / name; }
  Result one_process(const std::string& grid, const std::string& name) const {
    return run(grid + " --threads 2 --out " + folder(name).string());
  }
  Result two_ranks(const std::string& grid, const std::string& name) const {
    const std::string command = binary_ + " " + grid + " --threads 1 --out " + folder(name).string();
    return run_command(serene::testing::two_ranks(command));
  }
  // Runs `script` (stop_when_ready_script) and returns its outcome.
  Result run_script(const std::string& script) const {
    return run_command("bash " + write_file("stop.sh", script).string());
  }
  void expect_same_results(const std::string& name, const std::string& reference) const {
    serene::testing::expect_same_campaign_folder(folder(name), folder(reference));
  }
};

TEST_F(CampaignOverRanks, TwoRanksWriteTheFoldersOfOneProcessThenOneProcessSkipsThem) {
  const Result single = one_process(kTwoTasks, "single");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const Result spread = two_ranks(kTwoTasks, "spread");
  ASSERT_EQ(spread.exit_code, 0) << spread.err;
  EXPECT_EQ(folder_contents(folder("spread"), ".csv").size(), 24u);  // SERENE 4 CSVs, NS 2; x 2 seeds x 2 tasks
  expect_same_results("spread", "single");

  // Each rank printed its 4 lines whole, then rank 0 the closing line.
  std::istringstream lines(spread.out);
  const std::regex run_line(R"(\[rank [01], [1-4]/4\] (redarm|hardmaze) (serene|ns) seed [12]: done in .*)");
  std::size_t run_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (std::regex_match(line, run_line))
      ++run_lines;
    else
      EXPECT_EQ(line, "serene_campaign: every run of " + folder("spread").string() +
                          " is complete (8 runs over 2 ranks: 8 done, 0 skipped)");
  }
  EXPECT_EQ(run_lines, 8u) << spread.out;
  EXPECT_EQ(occurrences(spread.out, "[rank 0, "), 4u) << spread.out;
  EXPECT_EQ(occurrences(spread.out, "[rank 1, "), 4u) << spread.out;

  const auto before = folder_snapshot(folder("spread"));
  const Result again = one_process(kTwoTasks, "spread");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(occurrences(again.out, "complete, skipped"), 8u) << again.out;
  const auto after = folder_snapshot(folder("spread"));
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [name, state] : before)
    EXPECT_EQ(after.at(name).modified, state.modified) << name << " was rewritten";
}

TEST_F(CampaignOverRanks, ABadCommandStopsEveryRankWithOneLine) {
  const std::string one_seed = "--tasks redarm --algos ns --seeds 1 --budget 300";
  ASSERT_EQ(one_process(one_seed, "c").exit_code, 0);
  const std::string recorded = slurp(folder("c") / "campaign.json");
  // A grid that differs from the recorded one (only rank 0 reads it), and a
  // bad flag (every rank finds it).
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"--tasks redarm --algos ns --seeds 1-2 --budget 300", "pass --extend"},
      {"--tasks redarm --algos ns --seeds 2-1 --budget 300", "ends before it starts"}};
  for (const auto& [grid, what] : commands) {
    SCOPED_TRACE(grid);
    const Result result = two_ranks(grid, "c");
    EXPECT_EQ(result.exit_code, 2);
    const auto lines = error_lines(result.err, "serene_campaign");
    ASSERT_EQ(lines.size(), 1u) << result.err;
    EXPECT_EQ(lines[0].rfind("serene_campaign: error: ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(what), std::string::npos) << lines[0];
  }
  EXPECT_EQ(slurp(folder("c") / "campaign.json"), recorded);
  EXPECT_FALSE(fs::exists(folder("c") / "redarm" / "ns" / "seed_2"));
}

TEST_F(CampaignOverRanks, AFailedRunStopsItsRankWhileTheOtherFinishesItsShare) {
  const std::string grid = "--tasks redarm --algos ns --seeds 1-4 --budget 300";
  ASSERT_EQ(one_process(grid, "c").exit_code, 0);
  // Seed 1 (rank 0's first run) gets a corrupt checkpoint, so its --resume
  // fails; seeds 2 to 4 are to be run again.
  const fs::path runs = folder("c") / "redarm" / "ns";
  fs::remove(runs / "seed_1" / "summary.json");
  write_file("c/redarm/ns/seed_1/checkpoint.bin", "not a checkpoint");
  for (const char* seed : {"seed_2", "seed_3", "seed_4"}) fs::remove_all(runs / seed);

  const Result result = two_ranks(grid, "c");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.out.find("[rank 0, 1/2] redarm ns seed 1: failed (exit 2)"), std::string::npos) << result.out;
  EXPECT_EQ(error_lines(result.err, "serene_redarm").size(), 1u) << result.err;
  const auto lines = error_lines(result.err, "serene_campaign");
  ASSERT_EQ(lines.size(), 1u) << result.err;
  EXPECT_EQ(lines[0], "serene_campaign: error: failed: redarm ns seed 1 (4 runs over 2 ranks: 2 done, 0 skipped, "
                      "1 failed, 1 not started); their errors are above");
  EXPECT_FALSE(fs::exists(runs / "seed_3")) << "rank 0 started a run after its failure";
  EXPECT_TRUE(fs::exists(runs / "seed_2" / "summary.json"));
  EXPECT_TRUE(fs::exists(runs / "seed_4" / "summary.json"));
}

TEST_F(CampaignOverRanks, AStoppedCampaignIsFinishedOnAnyRankCount) {
  ASSERT_EQ(one_process(kCheckpointed, "reference").exit_code, 0);
  const std::string launch = binary_ + " " + kCheckpointed + " --threads 1 --out " + folder("c").string();
  const fs::path first = folder("c") / "redarm" / "ns" / "seed_1";

  // One process, interrupted once its first run is complete.
  const Result interrupted =
      run_script(serene::testing::stop_when_ready_script(launch, first / "summary.json", "TERM", -1));
  EXPECT_EQ(interrupted.exit_code, 128 + 15);
  EXPECT_NE(interrupted.err.find("interrupted; run the same command again to resume"), std::string::npos);
  // Without its summary, that run is to be resumed from its checkpoint.
  fs::remove(first / "summary.json");

  // Two ranks go on; rank 1 dies once rank 0 has resumed that run to its end,
  // and the launcher stops rank 0.
  const Result killed = run_script(
      serene::testing::stop_when_ready_script(serene::testing::two_ranks(launch), first / "summary.json", "KILL", 1));
  EXPECT_NE(killed.exit_code, 0);
  const auto lines = error_lines(killed.err, "serene_campaign");
  ASSERT_EQ(lines.size(), 1u) << killed.err;
  EXPECT_NE(lines[0].find("by the MPI launcher because a rank died or its node could not be reached; run the same "
                          "command again, on any number"),
            std::string::npos)
      << lines[0];

  // One process finishes what is left, to the files of the uninterrupted campaign.
  const Result finished = one_process(kCheckpointed, "c");
  ASSERT_EQ(finished.exit_code, 0) << finished.err;
  EXPECT_NE(finished.out.find("redarm ns seed 1: complete, skipped"), std::string::npos) << finished.out;
  EXPECT_LT(occurrences(finished.out, "complete, skipped"), 4u) << "the killed campaign left no run to do: " << finished.out;
  expect_same_results("c", "reference");
}

}  // namespace
}  // namespace serene
