// serene_campaign as a researcher runs it: the run folders of a tiny grid,
// skipping complete runs, redoing partial ones, both parallel modes, the
// campaign.json guard, failures and interrupts, and one-line errors.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <sstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/child_process.hpp"
#include "support/folder_snapshot.hpp"
#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::folder_contents;
using serene::testing::folder_snapshot;
using serene::testing::occurrences;
using serene::testing::Result;
using serene::testing::slurp;

// Two algorithms x two seeds on the arm at a small budget: about a second.
const std::string kTinyGrid = "--tasks redarm --algos serene,ns --seeds 1-2 --budget 2000";

class CampaignBinary : public serene::testing::TaskBinaryTest {
 protected:
  CampaignBinary() : TaskBinaryTest(SERENE_CAMPAIGN_BINARY, "serene_campaign") {}
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
};

TEST_F(CampaignBinary, BadFlagsGiveOneLineErrors) {
  const std::string to = " --out " + out("c");
  expect_error("--budget 10 --seeds 3-1" + to, "--seeds: range '3-1' ends before it starts");
  expect_error("--budget 0" + to, "--budget: '0' is not a positive number");
  expect_error("--budget 10 --tasks redarm,maze" + to, "--tasks: unknown name 'maze'");
  expect_error("--budget 10 --algos ns,bogus" + to, "--algos: unknown name 'bogus'");
  expect_error("--budget hardmaze=10 --tasks redarm,hardmaze" + to, "no budget for task redarm");
  expect_error("--budget 10 --parallel threads" + to, "--parallel");
  expect_error("--budget 10 --threads 0" + to, "--threads: must be a whole number in 1..256 (got 0)");
  expect_error("--budget 10" + to + " -- --seed 3", "--seed is set by the campaign itself");
  expect_error("--budget 10", "--out");
  EXPECT_FALSE(fs::exists(out("c")));
  // A folder that is not a campaign is left alone.
  write_file("notes.txt", "precious");
  expect_error("--budget 10 --out " + dir_.string(), "holds no campaign.json");
  EXPECT_EQ(slurp(dir_ / "notes.txt"), "precious");
  EXPECT_FALSE(fs::exists(dir_ / "campaign.lock"));
}

// --threads has the runs' range: more would be capped without a word (runs
// side by side) or fail every run after campaign.json is written (one run at a time).
TEST_F(CampaignBinary, ThreadsOutsideTheRunsRangeAreRefusedBeforeAnythingIsWritten) {
  for (const char* parallel : {"runs", "evaluations"}) {
    expect_error("--tasks redarm --algos rnd --seeds 1 --budget 10 --threads 100000 --parallel " + std::string(parallel) +
                     " --out " + out("c"),
                 "--threads: must be a whole number in 1..256 (got 100000)");
    EXPECT_FALSE(fs::exists(out("c"))) << parallel;
  }
}

TEST_F(CampaignBinary, TinyCampaignWritesRunFoldersThenSkipsThemUntouched) {
  const Result first = run(kTinyGrid + " --out " + out("c"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(occurrences(first.out, ": done in "), 4u) << first.out;
  EXPECT_NE(first.out.find("[4/4] "), std::string::npos) << first.out;
  for (const char* algorithm : {"serene", "ns"})
    for (const char* seed : {"seed_1", "seed_2"}) {
      const fs::path run = dir_ / "c" / "redarm" / algorithm / seed;
      for (const char* file : {"config.json", "metrics.csv", "novelty_archive.csv", "summary.json"})
        EXPECT_TRUE(fs::exists(run / file)) << run / file;
      const auto config = nlohmann::json::parse(slurp(run / "config.json"));
      EXPECT_EQ(config["algorithm"], algorithm);
      EXPECT_EQ(config["budget"], 2000);
      EXPECT_EQ("seed_" + std::to_string(config["seed"].get<int>()), seed);
    }
  const auto record = nlohmann::json::parse(slurp(dir_ / "c" / "campaign.json"));
  EXPECT_EQ(record["seeds"], nlohmann::json::parse("[1, 2]"));
  EXPECT_EQ(record["budgets"]["redarm"], 2000);

  const auto before = folder_snapshot(dir_ / "c");
  const Result second = run(kTinyGrid + " --out " + out("c"));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(occurrences(second.out, "complete, skipped"), 4u) << second.out;
  EXPECT_EQ(occurrences(second.out, ": done in "), 0u) << second.out;
  const auto after = folder_snapshot(dir_ / "c");
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [name, state] : before) {
    EXPECT_EQ(after.at(name).content, state.content) << name;
    EXPECT_EQ(after.at(name).modified, state.modified) << name << " was rewritten";
  }
}

TEST_F(CampaignBinary, PartialRunIsRedoneAndEndsIdentical) {
  ASSERT_EQ(run(kTinyGrid + " --out " + out("c")).exit_code, 0);
  const auto reference = folder_contents(dir_ / "c", ".csv");
  const fs::path broken = dir_ / "c" / "redarm" / "serene" / "seed_2";
  fs::remove(broken / "summary.json");
  fs::remove(broken / "reward_archive.csv");
  write_file("c/redarm/serene/seed_2/metrics.csv.tmp-99999", "half a file");
  std::ofstream(broken / "metrics.csv") << "evaluations\n1000\n";  // an earlier, shorter curve

  const Result again = run(kTinyGrid + " --out " + out("c"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(occurrences(again.out, "complete, skipped"), 3u) << again.out;
  EXPECT_NE(again.out.find("redarm serene seed 2: restarted, done in "), std::string::npos) << again.out;
  EXPECT_EQ(folder_contents(dir_ / "c", ".csv"), reference);
  EXPECT_TRUE(fs::exists(broken / "summary.json"));
  EXPECT_FALSE(fs::exists(broken / "metrics.csv.tmp-99999"));
}

TEST_F(CampaignBinary, RunsSideBySideAndOneAtATimeGiveIdenticalFolders) {
  ASSERT_EQ(run(kTinyGrid + " --parallel runs --threads 2 --out " + out("side")).exit_code, 0);
  ASSERT_EQ(run(kTinyGrid + " --parallel evaluations --threads 2 --out " + out("sequential")).exit_code, 0);
  const auto side = folder_contents(dir_ / "side", ".csv");
  EXPECT_EQ(side.size(), 12u);  // SERENE: metrics, 2 archives, emitters; NS: metrics, archive; x 2 seeds
  EXPECT_EQ(side, folder_contents(dir_ / "sequential", ".csv"));
}

TEST_F(CampaignBinary, RecordedGridIsEnforcedAndExtendedOnlyOnRequest) {
  const std::string one_seed = "--tasks redarm --algos ns --seeds 1 --budget 1000 --out " + out("c");
  ASSERT_EQ(run(one_seed).exit_code, 0);
  const std::string two_seeds = "--tasks redarm --algos ns --seeds 1-2 --budget 1000 --out " + out("c");
  expect_error(two_seeds, "pass --extend");
  expect_error("--tasks redarm --algos ns --seeds 1 --budget 1500 --out " + out("c"), "budget of 1000");
  expect_error(one_seed + " -- --sigma 0.1", "run flags");
  EXPECT_FALSE(fs::exists(dir_ / "c" / "redarm" / "ns" / "seed_2"));

  const Result extended = run(two_seeds + " --extend");
  ASSERT_EQ(extended.exit_code, 0) << extended.err;
  EXPECT_NE(extended.out.find("ns seed 1: complete, skipped"), std::string::npos) << extended.out;
  EXPECT_NE(extended.out.find("ns seed 2: done in"), std::string::npos) << extended.out;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "c" / "campaign.json"))["seeds"], nlohmann::json::parse("[1, 2]"));
  // The extended grid is now the recorded one.
  EXPECT_EQ(run(two_seeds).exit_code, 0);
}

TEST_F(CampaignBinary, RunFlagsReachEveryRunsConfigJson) {
  const Result result = run("--tasks redarm,hardmaze --algos rnd --seeds 1 --budget 40 --out " + out("c") +
                            " -- --math fast --episode-steps 20");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* task : {"redarm", "hardmaze"}) {
    const auto config = nlohmann::json::parse(slurp(dir_ / "c" / task / "rnd" / "seed_1" / "config.json"));
    EXPECT_EQ(config.at("math"), "fast") << task;
    EXPECT_EQ(config.at("episode_steps"), 20) << task;
  }
}

TEST_F(CampaignBinary, FailedRunStopsTheCampaignWithItsError) {
  const std::string grid = "--tasks redarm --algos ns --seeds 1-3 --budget 1000 --threads 1 --out " + out("c");
  ASSERT_EQ(run(grid).exit_code, 0);
  // Seed 1 gets a corrupt checkpoint, so its --resume fails; seeds 2 and 3 are to be run again.
  const fs::path runs = dir_ / "c" / "redarm" / "ns";
  fs::remove(runs / "seed_1" / "summary.json");
  write_file("c/redarm/ns/seed_1/checkpoint.bin", "not a checkpoint");
  for (const char* seed : {"seed_2", "seed_3"}) fs::remove_all(runs / seed);
  const Result result = run(grid);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("serene_redarm: error: "), std::string::npos) << result.err;
  EXPECT_NE(result.out.find("[1/3] redarm ns seed 1: failed (exit 2)"), std::string::npos) << result.out;
  EXPECT_EQ(occurrences(result.out, "failed"), 1u) << "no run starts after a failure: " << result.out;
  EXPECT_FALSE(fs::exists(runs / "seed_2"));
}

TEST_F(CampaignBinary, BadRunFlagsAreRefusedBeforeCampaignJsonRecordsThem) {
  const std::string grid = "--tasks redarm --algos ns --seeds 1 --budget 300 --out " + out("c");
  expect_error(grid + " -- --bogus", "run flags after --, for task redarm: The following argument was not expected: --bogus");
  expect_error(grid + " -- --episode-steps 0", "run flags after --, for task redarm: --episode-steps");
  expect_error(grid + " -- --help", "--help is not a run flag");
  expect_error(grid + " -- --math slow", "run flags after --, for task redarm: --math: slow not in {exact,fast}");
  expect_error("--tasks hardmaze --algos ns --seeds 1 --budget 300 --out " + out("c") + " -- --map " +
                   (dir_ / "no_such.pbm").string(),
               "run flags after --, for task hardmaze: ");
  EXPECT_FALSE(fs::exists(out("c")));
  // The corrected command is not held to the bad flags, and a campaign's
  // recorded flags are not replaced by bad ones.
  ASSERT_EQ(run(grid + " -- --sigma 0.1").exit_code, 0);
  const std::string recorded = slurp(dir_ / "c" / "campaign.json");
  expect_error(grid + " -- --sigma -1", "run flags after --, for task redarm: --sigma");
  EXPECT_EQ(slurp(dir_ / "c" / "campaign.json"), recorded);
}

TEST_F(CampaignBinary, ASecondCampaignOnAFolderInUseIsRefused) {
  // A run of a second or more: the second command starts well before it ends.
  const std::string grid = "--tasks redarm --algos ns --seeds 1 --budget 6000 --threads 1 --out " + out("c");
  const auto spawn = [&](const std::string& stderr_name) {
    std::vector<std::string> arguments;
    std::istringstream words(grid);
    for (std::string word; words >> word;) arguments.push_back(word);
    return serene::testing::spawn_child(SERENE_CAMPAIGN_BINARY, arguments, (dir_ / stderr_name).string());
  };
  const auto exit_code = [](pid_t child) {
    int status = 0;
    return waitpid(child, &status, 0) == child && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const pid_t first = spawn("first.err");
  ASSERT_GT(first, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(dir_ / "c" / "campaign.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  expect_error(grid, " is in use by another serene_campaign");
  EXPECT_EQ(exit_code(first), 0);
  // Once it has ended, the same command finds the runs complete.
  const Result after = run(grid);
  EXPECT_EQ(after.exit_code, 0) << after.err;
  EXPECT_EQ(occurrences(after.out, "complete, skipped"), 1u) << after.out;

  // Two started at once on a new folder: one runs, the other is refused as
  // in use (never "holds no campaign.json").
  fs::remove_all(dir_ / "c");
  const pid_t one = spawn("one.err"), other = spawn("other.err");
  ASSERT_GT(one, 0);
  ASSERT_GT(other, 0);
  const int one_code = exit_code(one), other_code = exit_code(other);
  EXPECT_EQ(std::min(one_code, other_code), 0);
  ASSERT_EQ(std::max(one_code, other_code), 2);
  // One line (this test's long paths lose their middles to fit in 240 characters).
  const std::string refused = slurp(dir_ / (one_code == 2 ? "one.err" : "other.err"));
  expect_one_error_line(refused);
  EXPECT_NE(refused.find(" is in use by another serene_campaign (it holds "), std::string::npos) << refused;
  const std::string end = "/c/campaign.lock); wait for it to end, or stop it\n";
  EXPECT_EQ(refused.substr(refused.size() - end.size()), end) << refused;
}

TEST_F(CampaignBinary, InterruptedCampaignResumesToTheSameResults) {
  const std::string grid = "--tasks redarm --algos ns,rnd --seeds 1-2 --budget 4000 --threads 2";
  ASSERT_EQ(run(grid + " --out " + out("reference")).exit_code, 0);

  const std::string folder = out("c");
  const pid_t pid = serene::testing::spawn_child(
      SERENE_CAMPAIGN_BINARY,
      {"--tasks", "redarm", "--algos", "ns,rnd", "--seeds", "1-2", "--budget", "4000", "--threads", "2", "--out", folder},
      (dir_ / "interrupt.err").string());
  ASSERT_GT(pid, 0);
  // Interrupt once the first run is complete, with the others still to do.
  const fs::path first = fs::path(folder) / "redarm" / "ns" / "seed_1" / "summary.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_NE(slurp(dir_ / "interrupt.err").find("interrupted; run the same command again to resume"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(folder) / "redarm" / "rnd" / "seed_2" / "summary.json"));

  const Result resumed = run(grid + " --out " + folder);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("redarm ns seed 1: complete, skipped"), std::string::npos) << resumed.out;
  EXPECT_EQ(folder_contents(folder, ".csv"), folder_contents(dir_ / "reference", ".csv"));
}

TEST_F(CampaignBinary, QuietTaskRunPrintsNothing) {
  // The campaign runs tasks with --quiet so that runs side by side do not mix their lines.
  const std::string run_rnd = std::string(SERENE_REDARM_BINARY) + " --algo rnd --budget 200 --threads 1 --out ";
  ASSERT_EQ(std::system((run_rnd + out("loud") + " > " + out("loud.txt") + " 2>&1").c_str()), 0);
  ASSERT_EQ(std::system((run_rnd + out("quiet") + " --quiet > " + out("quiet.txt") + " 2>&1").c_str()), 0);
  EXPECT_NE(slurp(dir_ / "loud.txt"), "");
  EXPECT_EQ(slurp(dir_ / "quiet.txt"), "");
  EXPECT_EQ(slurp(dir_ / "quiet" / "metrics.csv"), slurp(dir_ / "loud" / "metrics.csv"));
}

}  // namespace
}  // namespace serene
