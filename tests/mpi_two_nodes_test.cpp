// Runs over two MPI nodes simulated on this machine (support/two_nodes.hpp):
// Open MPI over TCP between two network namespaces, started through an rsh
// agent. A spread run and a campaign write the files of the single-process
// run, and a link cut midway ends the launch with one error line within
// seconds, not a hang, leaving a folder that one process finishes to the
// same files. Needs root; skipped otherwise, with the reason.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "support/mpi_launch.hpp"
#include "support/same_results.hpp"
#include "support/task_binary_test.hpp"
#include "support/two_nodes.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::error_lines;
using serene::testing::occurrences;
using serene::testing::Result;
using serene::testing::slurp;

// How long a cut launch may take to end: the daemons' probes give the link
// up within about 4 s, and then the launcher stops every rank.
constexpr double kCutEndsWithin = 60;

class OverTwoNodes : public serene::testing::TaskBinaryTest {
 protected:
  OverTwoNodes() : TaskBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}

  void SetUp() override {
    TaskBinaryTest::SetUp();
    nodes_ = std::make_unique<serene::testing::TwoNodes>(dir_);
    if (!nodes_->unavailable().empty()) GTEST_SKIP() << nodes_->unavailable();
  }
  void TearDown() override {
    nodes_.reset();
    TaskBinaryTest::TearDown();
  }

  // Starts `command` over the two nodes, cuts the link once `ready` exists,
  // and expects the launch to end within kCutEndsWithin seconds with one
  // error line from `program` (or, if the launcher ended first, its own)
  // and, then, no process left on node B before the folder is used again.
  void expect_cut_stops(const std::string& command, const fs::path& ready, const std::string& program,
                        const std::string& reason, bool node_b_ends_alone = true) const {
    const std::string script = serene::testing::when_ready_script(nodes_->two_ranks(command, 120), ready,
                                                                  nodes_->cut_link());
    const auto start = std::chrono::steady_clock::now();
    const Result cut = run_command("bash " + write_file("cut.sh", script).string());
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    EXPECT_NE(cut.exit_code, 0);
    EXPECT_LT(took.count(), kCutEndsWithin) << "the launch hung after the cut";
    const auto lines = error_lines(cut.err, program);
    ASSERT_LE(lines.size(), 1u) << cut.err;
    if (lines.empty()) {
      // Open MPI's launcher can exit before it forwards the line rank 0
      // writes as it is stopped (seen once in CI, under load; docs/cli.md,
      // "Across nodes"): then its own message is the one that says why.
      EXPECT_NE(cut.err.find("ORTE has lost communication with a remote daemon"), std::string::npos) << cut.err;
    } else {
      EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
      EXPECT_LE(lines[0].size(), 240u);
    }
    if (node_b_ends_alone) {
      EXPECT_TRUE(nodes_->idle_within(30)) << "node B still runs 30 s after the launch ended";
    } else if (!nodes_->idle_within(30)) {
      // A campaign's rank cut off may stay blocked there (docs/cli.md, "Across nodes").
      nodes_->stop_node_b();
    }
  }

  std::unique_ptr<serene::testing::TwoNodes> nodes_;
};

TEST_F(OverTwoNodes, ASpreadRunWritesTheFilesOfOneProcess) {
  // SERENE on HardMaze: its exploration's batches and its emitters' steps travel.
  const std::string arguments = " --algo serene --budget 1200 --episode-steps 400 --seed 3 --chunk-size 300";
  const fs::path single = dir_ / "single", spread = dir_ / "spread";
  const Result one = run(arguments + " --threads 2 --out " + single.string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const Result two = run_command(nodes_->two_ranks(binary_ + arguments + " --threads 1 --out " + spread.string()));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  serene::testing::expect_same_run_folder(spread, single);
  EXPECT_EQ(nlohmann::json::parse(slurp(spread / "config.json"))["ranks"], 2);
}

TEST_F(OverTwoNodes, ACampaignWritesTheFoldersOfOneProcess) {
  const std::string campaign = std::string(SERENE_CAMPAIGN_BINARY) +
                               " --tasks redarm,hardmaze --algos serene,ns --seeds 1 --budget redarm=2000,hardmaze=200";
  const Result one = run_command(campaign + " --threads 2 --out " + (dir_ / "single").string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const Result two = run_command(nodes_->two_ranks(campaign + " --threads 1 --out " + (dir_ / "spread").string()));
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(occurrences(two.out, "[rank 1, "), 2u) << two.out;
  serene::testing::expect_same_campaign_folder(dir_ / "spread", dir_ / "single");
}

TEST_F(OverTwoNodes, ACutLinkStopsASpreadRunWhoseFolderResumesToTheSameFiles) {
  const std::string arguments = " --algo ns --budget 6000 --episode-steps 400 --seed 5 --checkpoint-every 500";
  const fs::path reference = dir_ / "reference", cut = dir_ / "cut";
  const Result one = run(arguments + " --threads 2 --out " + reference.string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  // Every NS generation is spread, so rank 0 waits on the cut-off rank 1.
  expect_cut_stops(binary_ + arguments + " --threads 1 --out " + cut.string(), cut / "checkpoint.bin",
                   "serene_hardmaze", "stopped by the MPI launcher, most likely because another rank died or its node "
                                      "could not be reached");
  EXPECT_FALSE(fs::exists(cut / "summary.json"));
  const Result resumed = run("--resume " + cut.string() + " --threads 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  serene::testing::expect_same_run_folder(cut, reference);
}

TEST_F(OverTwoNodes, ACutLinkStopsACampaignThatOneProcessFinishesToTheSameFiles) {
  const std::string campaign = std::string(SERENE_CAMPAIGN_BINARY) +
                               " --tasks redarm --algos ns,rnd --seeds 1-2 --budget 6000 --checkpoint-every 500";
  const Result reference = run_command(campaign + " --threads 2 --out " + (dir_ / "reference").string());
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  // Cut once rank 0's first run has its first checkpoint: rank 0 goes on
  // alone (its runs need no messages) until the launcher stops it.
  expect_cut_stops(campaign + " --threads 1 --out " + (dir_ / "c").string(), dir_ / "c" / "redarm" / "ns" / "seed_1" / "checkpoint.bin", "serene_campaign",
                   "by the MPI launcher because a rank died or its node could not be reached; run the same command "
                   "again, on any number of ranks, to resume",
                   false);
  // The runs the campaign had started may go on to their end without it, so
  // what is left to do varies; the files must not.
  const Result finished = run_command(campaign + " --threads 2 --out " + (dir_ / "c").string());
  ASSERT_EQ(finished.exit_code, 0) << finished.err;
  serene::testing::expect_same_campaign_folder(dir_ / "c", dir_ / "reference");
}

}  // namespace
}  // namespace serene
