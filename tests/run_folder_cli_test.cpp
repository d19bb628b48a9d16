// What --out may name and what --overwrite replaces (docs/cli.md, "Run
// folder"): a run replaces the whole file set of the run before it, never a
// file of the user's own, and never a device, a FIFO or a link's target type.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "support/child_process.hpp"
#include "support/folder_snapshot.hpp"
#include "support/task_binary_test.hpp"
#include "experiment/files/atomic_file.hpp"
#include "experiment/output/output_dir.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::folder_contents;
using serene::testing::Result;
using serene::testing::slurp;

class RunFolderOutput : public serene::testing::TaskBinaryTest {
 protected:
  RunFolderOutput() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}

  // A finished SERENE run: it writes emitters.csv and reward_archive.csv,
  // which an NS run does not.
  fs::path serene_run(const std::string& name) {
    const fs::path out = dir_ / name;
    const Result result = run("--algo serene --budget 400 --chunk-size 100 --episode-steps 20 --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    EXPECT_TRUE(fs::exists(out / "emitters.csv") && fs::exists(out / "reward_archive.csv"));
    return out;
  }
  // One arm genome (228 genes), all zero, for --eval.
  fs::path zero_genome_file() {
    std::string row = "0";
    for (int g = 1; g < 228; ++g) row += ",0";
    return write_file("genomes.csv", row + "\n");
  }
  fs::path fifo(const std::string& name) {
    const fs::path path = dir_ / name;
    EXPECT_EQ(mkfifo(path.c_str(), 0600), 0);
    return path;
  }
};

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

TEST_F(RunFolderOutput, OverwriteReplacesTheWholeFileSetOfTheEarlierRun) {
  const fs::path out = serene_run("run");
  std::ofstream(out / "notes.txt") << "the user's own\n";
  const std::string ns = "--algo ns --budget 300 --episode-steps 20 --out ";
  ASSERT_EQ(run(ns + out.string() + " --overwrite").exit_code, 0);
  const fs::path fresh = dir_ / "fresh";
  ASSERT_EQ(run(ns + fresh.string()).exit_code, 0);
  std::set<std::string> expected = names_in(fresh);
  expected.insert("notes.txt");
  EXPECT_EQ(names_in(out), expected);  // no emitters.csv nor reward_archive.csv left
  EXPECT_EQ(slurp(out / "notes.txt"), "the user's own\n");
  EXPECT_EQ(slurp(out / "novelty_archive.csv"), slurp(fresh / "novelty_archive.csv"));
}

TEST_F(RunFolderOutput, OverwriteIntoAFolderThatHoldsNoRunKeepsItsCsvFiles) {
  const fs::path out = dir_ / "mine";
  fs::create_directories(out);
  std::ofstream(out / "data.csv") << "1,2\n";
  ASSERT_EQ(run("--algo ns --budget 200 --episode-steps 20 --overwrite --out " + out.string()).exit_code, 0);
  EXPECT_EQ(slurp(out / "data.csv"), "1,2\n");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// Killed at any moment, the folder holds files of one run only: part of the
// earlier run (unchanged), or the new run's.
TEST_F(RunFolderOutput, AReplacementKilledAtAnyMomentNeverMixesTwoRuns) {
  const fs::path pristine = serene_run("pristine");
  const auto earlier = folder_contents(pristine);
  const fs::path out = dir_ / "run";
  bool saw_new_run = false;
  for (int delay_ms : {0, 2, 5, 10, 20, 40, 80, 160, 400}) {
    SCOPED_TRACE(delay_ms);
    fs::remove_all(out);
    fs::copy(pristine, out);
    const pid_t child = serene::testing::spawn_child(
        SERENE_REDARM_BINARY, {"--algo", "ns", "--budget", "100000000", "--threads", "1", "--overwrite", "--out",
                               out.string()});
    ASSERT_GT(child, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(fs::exists(out / "config.json"));
    const auto now = folder_contents(out);
    const bool earlier_run = now.at("config.json") == earlier.at("config.json");
    saw_new_run = saw_new_run || !earlier_run;
    for (const auto& [name, content] : now) {
      if (name.rfind(".serene-write-test", 0) == 0) continue;  // the writability probe
      // A write killed before its rename leaves its temporary: never read as a
      // run file, and removed by the next run in this folder.
      if (!temporary_target(name).empty()) continue;
      if (earlier_run)
        EXPECT_TRUE(earlier.count(name) && earlier.at(name) == content) << name;
      else
        EXPECT_TRUE(!earlier.count(name) || earlier.at(name) != content) << name << " is the earlier run's";
    }
  }
  EXPECT_TRUE(saw_new_run);
}

// A run holds its folder while it runs: a --resume or an --overwrite beside
// it is refused as in use (exit code 2), before it removes or writes
// anything, rather than racing it for the folder's files.
TEST_F(RunFolderOutput, AFolderInUseByARunIsRefused) {
  const fs::path out = dir_ / "run";
  const pid_t child = serene::testing::spawn_child(
      SERENE_REDARM_BINARY, {"--algo", "ns", "--budget", "100000000", "--threads", "1", "--checkpoint-every", "200",
                             "--out", out.string()});
  ASSERT_GT(child, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(out / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::string in_use = "--out " + out.string() + " is in use by another run";
  const std::string guard = "timeout -k 5 60 " + binary_ + " ";
  for (const std::string& command : {"--resume " + out.string(), "--budget 10 --overwrite --out " + out.string()}) {
    SCOPED_TRACE(command);
    const Result refused = run_command(guard + command);
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_EQ(refused.err.rfind("serene_redarm: error: " + in_use, 0), 0u) << refused.err;
  }
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  // The kernel released the lock with the killed process.
  const Result replaced = run("--algo ns --budget 10 --overwrite --out " + out.string());
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
}

TEST_F(RunFolderOutput, RefusesAnOutThatIsNeitherAFolderNorARegularFile) {
  const fs::path pipe = fifo("pipe");
  const fs::path link = dir_ / "link";
  fs::create_symlink(pipe, link);
  const fs::path dangling = dir_ / "dangling";
  fs::create_symlink(dir_ / "nothing", dangling);
  const fs::path good = zero_genome_file();
  for (const fs::path& out : {pipe, link}) {
    expect_error("--budget 10 --overwrite --out " + out.string(), "a FIFO, not a folder");
    expect_error("--eval " + good.string() + " --overwrite --out " + out.string(), "a FIFO, not a regular file");
  }
  expect_error("--eval " + good.string() + " --overwrite --out " + link.string(), "a symbolic link to a FIFO");
  expect_error("--eval " + good.string() + " --overwrite --out " + dangling.string(), "a symbolic link to nothing");
  expect_error("--budget 10 --out " + dangling.string(), "a symbolic link to nothing, not a folder");
  EXPECT_EQ(fs::symlink_status(pipe).type(), fs::file_type::fifo);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(dir_ / "nothing"));
}

TEST_F(RunFolderOutput, ARunFileNameHeldByAFifoIsRefusedBeforeAnythingIsRemoved) {
  const fs::path out = serene_run("run");
  fs::remove(out / "metrics.csv");
  ASSERT_EQ(mkfifo((out / "metrics.csv").c_str(), 0600), 0);
  const auto before = folder_contents(out);
  expect_error("--algo ns --budget 200 --overwrite --out " + out.string(), "holds metrics.csv, which is a FIFO");
  EXPECT_EQ(folder_contents(out), before);
  EXPECT_EQ(fs::symlink_status(out / "metrics.csv").type(), fs::file_type::fifo);
}

TEST_F(RunFolderOutput, ResultsThroughALinkReplaceTheFileItNamesAndKeepTheLink) {
  const fs::path good = zero_genome_file();
  const fs::path target = write_file("target.csv", "earlier\n");
  const fs::path link = dir_ / "results.csv";
  fs::create_symlink(target, link);
  const Result result = run("--eval " + good.string() + " --overwrite --out " + link.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(serene::testing::csv_header(slurp(target)), "bd_x,bd_y,reward,area,stop_step");
}

TEST(OutputFile, RefusesADeviceSuchAsDevNull) {
  try {
    check_output_file("/dev/null", /*overwrite=*/true);
    ADD_FAILURE() << "accepted /dev/null";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("is a character device, not a regular file"), std::string::npos)
        << error.what();
  }
}

TEST(AtomicFile, AFifoAtTheTemporaryNameNeitherBlocksTheWriteNorReceivesIt) {
  const fs::path dir = fs::temp_directory_path() / ("serene_atomic_fifo_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "metrics.csv";
  const std::string temporary = file.string() + ".tmp-" + std::to_string(getpid());
  ASSERT_EQ(mkfifo(temporary.c_str(), 0600), 0);
  write_file_atomically(file.string(), "evaluations\n");
  EXPECT_EQ(slurp(file), "evaluations\n");
  EXPECT_FALSE(fs::exists(fs::symlink_status(temporary)));
  fs::remove_all(dir);
}

TEST(RunFiles, AreWhatARunWritesAndTheTemporariesOfThem) {
  for (const char* name : {"config.json", "summary.json", "checkpoint.bin", "emitters.csv", "metrics.csv.tmp-12"})
    EXPECT_TRUE(is_run_file(name)) << name;
  for (const char* name : {"notes.txt", "config.json.bak", "plot.png", "metrics.csv.tmp-", "metrics.csv.tmp-x"})
    EXPECT_FALSE(is_run_file(name)) << name;
}

}  // namespace
}  // namespace serene
