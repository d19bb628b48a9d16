// One version everywhere: every binary's --version prints the same line,
// config.json records the version and commit, and a run folder written
// before config.json had them (or by another build) still resumes, to the
// same files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "experiment/run/version.hpp"
#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;

class VersionCli : public serene::testing::TaskBinaryTest {
 protected:
  VersionCli() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}
};

TEST_F(VersionCli, EveryBinaryPrintsTheSameVersionLine) {
  const std::vector<std::pair<std::string, std::string>> binaries = {
      {SERENE_REDARM_BINARY, "serene_redarm"},
      {SERENE_HARDMAZE_BINARY, "serene_hardmaze"},
      {SERENE_CURLING_BINARY, "serene_curling"},
      {SERENE_CAMPAIGN_BINARY, "serene_campaign"},
#ifdef SERENE_ANTMAZE_BINARY
      {SERENE_ANTMAZE_BINARY, "serene_antmaze"},
#endif
#ifdef SERENE_BENCH_BINARY  // the benchmarks, where SERENE_BUILD_BENCH builds them (tests/CMakeLists.txt)
      {SERENE_BENCH_BINARY, "serene_bench"},
      {SERENE_CURLING_AGREEMENT_BINARY, "curling_agreement"},
#endif
#ifdef SERENE_SPREAD_LATENCY_BINARY
      {SERENE_SPREAD_LATENCY_BINARY, "serene_spread_latency"},
#endif
  };
  for (const auto& [binary, program] : binaries) {
    SCOPED_TRACE(program);
    const Result result = run_command(binary + " --version");
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.out, version_line(program) + "\n");
    EXPECT_EQ(result.err, "");
  }
  EXPECT_TRUE(std::regex_match(project_version(), std::regex(R"(\d+\.\d+\.\d+)"))) << project_version();
  // Built from this checkout (the test suite is): the commit is known.
  EXPECT_TRUE(std::regex_match(build_commit(), std::regex("[0-9a-f]{40}(-dirty)?"))) << build_commit();
  EXPECT_EQ(version_line("serene_redarm"), "serene_redarm " + project_version() + " (commit " + build_commit() + ")");
}

TEST_F(VersionCli, ConfigJsonRecordsTheVersionAndAnOldFolderWithoutItResumes) {
  const std::string flags = " --algo ns --budget 600 --pop-size 20 --threads 1 --quiet";
  const fs::path whole = dir_ / "whole", old = dir_ / "old";
  ASSERT_EQ(run(flags + " --out " + whole.string()).exit_code, 0);
  const nlohmann::json config = nlohmann::json::parse(slurp(whole / "config.json"));
  EXPECT_EQ(config.at("version"), project_version());
  EXPECT_EQ(config.at("commit"), build_commit());

  // A checkpointed run cut after its first checkpoint, its config.json as an
  // earlier build wrote it: without version and commit.
  ASSERT_EQ(run(flags + " --checkpoint-every 200 --out " + old.string()).exit_code, 0);
  for (const auto& entry : fs::directory_iterator(old))
    if (entry.path().filename() != "config.json" && entry.path().filename() != "checkpoint.bin")
      fs::remove(entry.path());
  nlohmann::json earlier = nlohmann::json::parse(slurp(old / "config.json"));
  earlier.erase("version");
  earlier.erase("commit");
  std::ofstream(old / "config.json") << earlier.dump(2) << "\n";
  const Result resumed = run("--resume " + old.string() + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  // Kept as it was: the run's record is the build that started it.
  EXPECT_EQ(nlohmann::json::parse(slurp(old / "config.json")), earlier);
  for (const char* file : {"metrics.csv", "novelty_archive.csv"}) EXPECT_EQ(slurp(old / file), slurp(whole / file)) << file;

  // A config.json of another version agrees with the checkpoint too.
  earlier["version"] = "0.0.1";
  std::ofstream(old / "config.json") << earlier.dump(2) << "\n";
  fs::remove(old / "summary.json");
  const Result again = run("--resume " + old.string() + " --quiet");
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

}  // namespace
}  // namespace serene
