// --checkpoint-every and --resume through the task binaries: a run stopped
// after a checkpoint (or killed with SIGKILL between two) and resumed ends
// byte for byte like an uninterrupted run, for every algorithm; a checkpoint
// that cannot continue this run is refused without touching its folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/child_process.hpp"
#include "support/folder_snapshot.hpp"
#include "support/task_binary_test.hpp"
#include "experiment/checkpoint/checkpoint_file.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::folder_contents;
using serene::testing::Result;
using serene::testing::slurp;

// The outputs of a run that must not depend on interruptions: every CSV, and
// summary.json without its timing.
std::map<std::string, std::string> results_of(const fs::path& dir) {
  std::map<std::string, std::string> results;
  for (const auto& [name, bytes] : folder_contents(dir)) {
    if (fs::path(name).extension() == ".csv") results[name] = bytes;
    if (name != "summary.json") continue;
    nlohmann::json summary = nlohmann::json::parse(bytes);
    for (const char* timing : {"wall_seconds", "evaluation_seconds", "evaluations_per_second"}) {
      EXPECT_TRUE(summary.contains(timing)) << timing;
      summary.erase(timing);
    }
    results[name] = summary.dump(2);
  }
  return results;
}

// What a run killed right after its last checkpoint leaves behind.
void keep_only_the_checkpoint(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != "config.json" && entry.path().filename() != kCheckpointFileName)
      fs::remove(entry.path());
}

long checkpointed_evaluations(const fs::path& dir) {
  return read_checkpoint((dir / kCheckpointFileName).string(), 2).journal.evaluations();
}

void expect_same_results(const std::map<std::string, std::string>& actual,
                         const std::map<std::string, std::string>& expected) {
  EXPECT_EQ(actual.size(), expected.size());
  for (const auto& [name, bytes] : expected) EXPECT_TRUE(actual.count(name) && actual.at(name) == bytes) << name;
}

class RedarmCheckpoints : public serene::testing::TaskBinaryTest {
 protected:
  RedarmCheckpoints() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}

  // Runs `arguments` with checkpoints to the end, cuts the folder back to its
  // last checkpoint, resumes it on 1 thread and compares with the end.
  // Returns the evaluations of that checkpoint. (That checkpointing does not
  // change a run is checked against runs without it below.)
  long check_resume_matches(const std::string& arguments, long every) {
    const fs::path resumed = dir_ / "resumed";
    const Result checkpointed =
        run(arguments + " --threads 2 --checkpoint-every " + std::to_string(every) + " --out " + resumed.string());
    EXPECT_EQ(checkpointed.exit_code, 0) << checkpointed.err;
    const auto expected = results_of(resumed);
    keep_only_the_checkpoint(resumed);
    const long at = checkpointed_evaluations(resumed);
    const Result continued = run("--resume " + resumed.string() + " --threads 1");
    EXPECT_EQ(continued.exit_code, 0) << continued.err;
    EXPECT_NE(continued.out.find("resumed after " + std::to_string(at) + " journaled evaluations"), std::string::npos)
        << continued.out;
    expect_same_results(results_of(resumed), expected);
    return at;
  }

  // The checkpoint at `at` of the SERENE run in "resumed" fell while emitters
  // ran: the emitter-phase count grows across the metrics rows (every 100
  // evaluations) around it.
  void expect_emitters_ran_around(long at) {
    std::vector<std::vector<long>> rows;
    std::istringstream lines(slurp(dir_ / "resumed" / "metrics.csv"));
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      std::vector<long> row;
      std::istringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');)
        row.push_back(std::stol(field.substr(0, field.find('.'))));
      rows.push_back(row);
    }
    const std::size_t before = at / 100 - 1;  // the row at floor(at / 100) * 100
    ASSERT_LT(before + 1, rows.size());
    EXPECT_LT(rows[before].back(), rows[before + 1].back()) << "no emitter step around evaluation " << at;
    EXPECT_GT(rows[before].back(), 0) << "the exploitation phase had not started";
  }

  // A finished checkpointed run cut back to its checkpoint: a resumable folder.
  fs::path interrupted_run(const std::string& name, const std::string& arguments) {
    const fs::path out = dir_ / name;
    const Result result = run(arguments + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    keep_only_the_checkpoint(out);
    return out;
  }

  // A refused --resume: exit 2, one error line naming `what`, the folder untouched.
  void expect_refusal(const std::string& arguments, const fs::path& folder, const std::string& what) {
    SCOPED_TRACE(arguments);
    const auto before = folder_contents(folder);
    const Result result = run(arguments);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_EQ(result.err.rfind("serene_redarm: error: ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find(what), std::string::npos) << result.err;
    EXPECT_EQ(folder_contents(folder), before);
  }
};

TEST_F(RedarmCheckpoints, SereneResumedMidEmitterPhaseEqualsTheUninterruptedRun) {
  const std::string arguments = "--algo serene --budget 3500 --seed 1 --metrics-every 100";
  const long at = check_resume_matches(arguments, 1350);
  EXPECT_LT(at, 3500);
  expect_emitters_ran_around(at);
}

TEST_F(RedarmCheckpoints, SereneWithParallelEmittersResumedEqualsTheUninterruptedRun) {
  // Checkpointed in the second exploitation phase, where several emitters run.
  const std::string arguments = "--algo serene --budget 5000 --seed 1 --metrics-every 100 --parallel-emitters 4";
  const long at = check_resume_matches(arguments, 4700);
  EXPECT_LT(at, 5000);
  expect_emitters_ran_around(at);
  // --resume took N = 4 back from config.json: it was not given again.
  const auto config = nlohmann::json::parse(slurp(dir_ / "resumed" / "config.json"));
  EXPECT_EQ(config["algorithm_settings"]["serene"]["parallel_emitters"], 4);
  // And N = 4 is not the paper's schedule: the run differs from N = 1's.
  const fs::path paper = dir_ / "paper";
  ASSERT_EQ(run("--algo serene --budget 5000 --seed 1 --metrics-every 100 --threads 2 --out " + paper.string())
                .exit_code,
            0);
  EXPECT_NE(slurp(paper / "reward_archive.csv"), slurp(dir_ / "resumed" / "reward_archive.csv"));
}

TEST_F(RedarmCheckpoints, SereneWithOneParallelEmitterIsTheDefaultRun) {
  const std::string arguments = "--algo serene --budget 3000 --seed 1 --threads 2 --metrics-every 100 --out ";
  const fs::path given = dir_ / "given", not_given = dir_ / "not_given";
  ASSERT_EQ(run(arguments + given.string() + " --parallel-emitters 1").exit_code, 0);
  ASSERT_EQ(run(arguments + not_given.string()).exit_code, 0);
  expect_same_results(results_of(given), results_of(not_given));
  EXPECT_EQ(slurp(given / "config.json"), slurp(not_given / "config.json"));
  EXPECT_FALSE(nlohmann::json::parse(slurp(given / "config.json"))["algorithm_settings"]["serene"].contains(
      "parallel_emitters"));
}

TEST_F(RedarmCheckpoints, EveryOtherAlgorithmResumedEqualsTheUninterruptedRun) {
  // Budgets and intervals that leave real work after the last checkpoint:
  // NS-like algorithms at 1300 of 1500, ME at 1200, CMA-ME after 2 of its 555-sample generations.
  const std::map<std::string, std::pair<std::string, long>> cases = {
      {"ns", {"--budget 1500", 600}},   {"nsga2", {"--budget 1500", 600}}, {"rnd", {"--budget 1500", 600}},
      {"me", {"--budget 1500", 600}},   {"cmame", {"--budget 1900", 1000}}};
  for (const auto& [algo, setup] : cases) {
    SCOPED_TRACE(algo);
    const long at = check_resume_matches("--algo " + algo + " --seed 4 --episode-steps 50 " + setup.first, setup.second);
    EXPECT_GT(at, 0);
    EXPECT_LT(at, std::stol(setup.first.substr(9)));
    fs::remove_all(dir_ / "resumed");
  }
}

// The checkpoint the run wrote when it first passed `evaluations`: its
// journal up to there (the other fields do not change over a run).
void roll_back_checkpoint(const fs::path& dir, long evaluations) {
  const std::string path = (dir / kCheckpointFileName).string();
  Checkpoint later = read_checkpoint(path, 2);
  Checkpoint earlier = later;
  earlier.journal = EvaluationJournal{};
  Evaluations batch;
  for (std::size_t b = 0; b < later.journal.batches() && earlier.journal.evaluations() < evaluations; ++b) {
    later.journal.copy_outcomes(b, batch);
    earlier.journal.append(later.journal.batch(b).genome_hash, batch);
  }
  write_checkpoint(path, earlier);
}

TEST_F(RedarmCheckpoints, AResumedRunCheckpointsAgainAndThreadsMayChangeEachTime) {
  // Stopped after its first checkpoint, resumed on 1 thread, stopped after
  // the last checkpoint, which the resumed process wrote, resumed on 2.
  const std::string arguments = "--algo ns --budget 2500 --seed 6 --episode-steps 50";
  const fs::path whole = dir_ / "whole", run_dir = dir_ / "run";
  ASSERT_EQ(run(arguments + " --threads 1 --out " + whole.string()).exit_code, 0);
  ASSERT_EQ(run(arguments + " --threads 2 --checkpoint-every 700 --out " + run_dir.string()).exit_code, 0);
  keep_only_the_checkpoint(run_dir);
  roll_back_checkpoint(run_dir, 700);
  ASSERT_EQ(checkpointed_evaluations(run_dir), 700);
  std::ofstream(run_dir / "checkpoint.bin.tmp-99999") << "what a writer killed before its rename leaves";
  ASSERT_EQ(run("--resume " + run_dir.string() + " --threads 1").exit_code, 0);
  expect_same_results(results_of(run_dir), results_of(whole));
  EXPECT_FALSE(fs::exists(run_dir / "checkpoint.bin.tmp-99999"));
  keep_only_the_checkpoint(run_dir);
  EXPECT_EQ(checkpointed_evaluations(run_dir), 2100);  // NS batches end at 100, 300, ..., 2100, 2300, 2500
  ASSERT_EQ(run("--resume " + run_dir.string() + " --threads 2").exit_code, 0);
  expect_same_results(results_of(run_dir), results_of(whole));
}

TEST_F(RedarmCheckpoints, ResumingAFinishedRunIsANoOp) {
  const fs::path out = dir_ / "done";
  ASSERT_EQ(run("--algo ns --budget 500 --checkpoint-every 200 --out " + out.string()).exit_code, 0);
  const auto before = folder_contents(out);
  const Result result = run("--resume " + out.string());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("holds a finished run (summary.json); nothing to resume"), std::string::npos) << result.out;
  EXPECT_EQ(folder_contents(out), before);
}

TEST_F(RedarmCheckpoints, ARestartWithOverwriteForgetsTheEarlierCheckpoint) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run("--algo ns --budget 500 --checkpoint-every 200 --out " + out.string()).exit_code, 0);
  expect_error("--algo ns --budget 300 --out " + out.string(), "not empty");
  ASSERT_EQ(run("--algo ns --budget 150 --checkpoint-every 200 --overwrite --out " + out.string()).exit_code, 0);
  EXPECT_FALSE(fs::exists(out / kCheckpointFileName));  // 150 < 200: this run saved none, the old one is gone
}

TEST_F(RedarmCheckpoints, RefusesWhatCannotContinueTheRun) {
  const fs::path ns = interrupted_run("ns", "--algo ns --budget 1500 --checkpoint-every 600");
  const std::string resume = "--resume " + ns.string();
  expect_refusal(resume + " --algo rnd", ns, "holds a checkpoint of algorithm ns; --algo rnd was given");
  expect_refusal(resume + " --budget 2000", ns, "settings differ from the checkpoint's: budget (checkpoint: 1500, now: 2000)");
  expect_refusal(resume + " --sigma 0.5", ns, "algorithm_settings/sigma (checkpoint: 0.05, now: 0.5)");
  expect_refusal(resume + " --overwrite", ns, "cannot take --overwrite");
  expect_refusal(resume + " --out " + (dir_ / "elsewhere").string(), ns, "names another folder");
  expect_refusal(resume + " --eval genomes.csv", ns, "cannot take --eval");

  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  std::ofstream(empty / "config.json") << "{}\n";
  expect_refusal("--resume " + empty.string(), empty, "holds no checkpoint");

  const std::string good = slurp(ns / kCheckpointFileName);
  const auto with_checkpoint = [&](const std::string& bytes) {
    std::ofstream(ns / kCheckpointFileName, std::ios::binary) << bytes;
  };
  std::string version = good;
  version[8] = 9;
  with_checkpoint(version);
  expect_refusal(resume, ns, "has format version 9; this build reads version 2");
  std::string magic = good;
  magic[0] = 'x';
  with_checkpoint(magic);
  expect_refusal(resume, ns, "bad magic");
  with_checkpoint(good.substr(0, good.size() / 2));
  expect_refusal(resume, ns, "checkpoint.bin is truncated");
  with_checkpoint(good);
  EXPECT_EQ(run(resume).exit_code, 0);

  expect_error("--algo ns --budget 100 --checkpoint-every 0 --out " + (dir_ / "zero").string(), "--checkpoint-every");
  EXPECT_FALSE(fs::exists(dir_ / "zero"));
}

TEST_F(RedarmCheckpoints, AFastMathRunResumesFastAndRefusesExact) {
  // Resumed, it goes on with the checkpoint's math: the same end as without the interruption.
  EXPECT_GT(check_resume_matches("--algo ns --seed 4 --episode-steps 50 --budget 1500 --math fast", 600), 0);
  const fs::path fast = interrupted_run("fast", "--algo ns --budget 1500 --episode-steps 50 --checkpoint-every 600 --math fast");
  expect_refusal("--resume " + fast.string() + " --math exact", fast,
                 "settings differ from the checkpoint's: math (checkpoint: \"fast\", now: unset)");
  const fs::path exact = interrupted_run("exact", "--algo ns --budget 1500 --episode-steps 50 --checkpoint-every 600");
  expect_refusal("--resume " + exact.string() + " --math fast", exact,
                 "settings differ from the checkpoint's: math (checkpoint: unset, now: \"fast\")");
}

// The checkpoint in `dir` rewritten by `change` (a valid checksum: the
// damage is in what it says, not in its bytes).
template <class Change>
void rewrite_checkpoint(const fs::path& dir, Change change) {
  const std::string path = (dir / kCheckpointFileName).string();
  Checkpoint checkpoint = read_checkpoint(path, 2);
  change(checkpoint);
  write_checkpoint(path, checkpoint);
}

// The journal of `checkpoint` with evaluation `index`'s outcome changed by `change(bd, reward, area)`.
template <class Change>
void change_outcome(Checkpoint& checkpoint, std::size_t index, Change change) {
  EvaluationJournal journal;
  Evaluations batch;
  std::size_t first = 0;
  for (std::size_t b = 0; b < checkpoint.journal.batches(); ++b) {
    checkpoint.journal.copy_outcomes(b, batch);
    if (index >= first && index < first + batch.size()) {
      const std::size_t i = index - first;
      change(&batch.bd[2 * i], batch.reward[i], batch.area[i]);
    }
    first += batch.size();
    journal.append(checkpoint.journal.batch(b).genome_hash, batch);
  }
  checkpoint.journal = journal;
}

TEST_F(RedarmCheckpoints, RefusesJournaledOutcomesNoEvaluationCouldGive) {
  const fs::path ns = interrupted_run("ns", "--algo ns --budget 1500 --checkpoint-every 600");
  const std::string resume = "--resume " + ns.string();
  const std::string good = slurp(ns / kCheckpointFileName);
  const auto refused_with = [&](const std::string& what, auto change) {
    rewrite_checkpoint(ns, change);
    expect_refusal(resume, ns, what);
    std::ofstream(ns / kCheckpointFileName, std::ios::binary) << good;
  };
  const auto outcome = [](std::size_t index, auto change) {
    return [=](Checkpoint& checkpoint) { change_outcome(checkpoint, index, change); };
  };
  const std::string corrupt = "checkpoint.bin is corrupt: ";
  refused_with(corrupt + "evaluation 17 has area 99; this task has 3 reward areas (-1: none)",
               outcome(17, [](double*, double&, int& area) { area = 99; }));
  refused_with(corrupt + "evaluation 0 has area 100000000",
               outcome(0, [](double*, double&, int& area) { area = 100000000; }));
  refused_with(corrupt + "evaluation 5 has area -2", outcome(5, [](double*, double&, int& area) { area = -2; }));
  refused_with(corrupt + "evaluation 3 has reward nan",
               outcome(3, [](double*, double& reward, int&) { reward = std::nan(""); }));
  refused_with(corrupt + "evaluation 3 has reward 1.5 in area 0",
               outcome(3, [](double*, double& reward, int& area) { reward = 1.5, area = 0; }));
  refused_with(corrupt + "evaluation 4 has reward 0.5 in area -1",
               outcome(4, [](double*, double& reward, int& area) { reward = 0.5, area = -1; }));
  refused_with(corrupt + "evaluation 1199 has a non-finite BD",
               outcome(1199, [](double* bd, double&, int&) { bd[1] = HUGE_VAL; }));
  refused_with(corrupt + "batch 7 is empty", [](Checkpoint& checkpoint) {
    checkpoint.journal.append(0, Evaluations{});
  });
  refused_with(corrupt + "it journals 2500 evaluations, more than the budget of 1500", [](Checkpoint& checkpoint) {
    Evaluations batch;
    checkpoint.journal.copy_outcomes(0, batch);
    for (int copies = 0; copies < 12; ++copies) checkpoint.journal.append(1, batch);
  });
  refused_with("checkpoint.bin is corrupt (its simulated seconds are not a finite time)",
               [](Checkpoint& checkpoint) { checkpoint.simulated_seconds = -1; });
  EXPECT_EQ(run(resume).exit_code, 0);
}

TEST_F(RedarmCheckpoints, ACheckpointThatIsAFifoIsRefusedNotWaitedOn) {
  const fs::path ns = interrupted_run("ns", "--algo ns --budget 1500 --checkpoint-every 600");
  fs::remove(ns / kCheckpointFileName);
  ASSERT_EQ(mkfifo((ns / kCheckpointFileName).c_str(), 0600), 0);
  const Result result = run_command("timeout 60 " + std::string(SERENE_REDARM_BINARY) + " --resume " + ns.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_NE(result.err.find("checkpoint.bin is not a regular file"), std::string::npos) << result.err;
}

TEST_F(RedarmCheckpoints, RefusesMalformedSettingsNamingTheField) {
  const fs::path ns = interrupted_run("ns", "--algo ns --budget 1500 --checkpoint-every 600");
  const std::string resume = "--resume " + ns.string();
  const std::string good = slurp(ns / kCheckpointFileName);
  const nlohmann::json settings = nlohmann::json::parse(read_checkpoint((ns / kCheckpointFileName).string(), 2).settings);
  const auto refused_with = [&](const std::string& what, auto change) {
    rewrite_checkpoint(ns, change);
    expect_refusal(resume, ns, what);
    std::ofstream(ns / kCheckpointFileName, std::ios::binary) << good;
  };
  const auto with_settings = [](const nlohmann::json& changed) {
    return [=](Checkpoint& checkpoint) { checkpoint.settings = changed.dump(); };
  };
  const std::string malformed = "checkpoint.bin is corrupt: its settings: ";
  refused_with(malformed + "not a JSON object (got array)", with_settings(nlohmann::json::array()));
  refused_with(malformed + "not a JSON object (got whole number)", with_settings(7));
  nlohmann::json changed = settings;
  changed["budget"] = "1500";
  refused_with(malformed + "budget must be a whole number (got \"1500\")", with_settings(changed));
  changed["budget"] = 1e308;  // a whole number's field cannot hold it
  refused_with(malformed + "budget must be a whole number (got 1e+308)", with_settings(changed));
  changed = settings;
  changed["algorithm_settings"]["sigma"] = 1;  // a real's field takes a whole number
  rewrite_checkpoint(ns, with_settings(changed));
  const Result whole_sigma = run(resume);  // past the kind check; config.json then disagrees
  EXPECT_NE(whole_sigma.err.find("sigma"), std::string::npos) << whole_sigma.err;
  EXPECT_EQ(whole_sigma.err.find("must be a"), std::string::npos) << whole_sigma.err;
  std::ofstream(ns / kCheckpointFileName, std::ios::binary) << good;
  changed = settings;
  changed["algorithm_settings"].erase("sigma");
  refused_with(malformed + "algorithm_settings/sigma is missing", with_settings(changed));
  changed = settings;
  changed["task_settings"] = nlohmann::json::array();
  refused_with(malformed + "task_settings/reward_areas is missing", with_settings(changed));
  changed = settings;
  changed["algorithm"] = 3;
  refused_with(malformed + "algorithm must be a string (got 3)", with_settings(changed));
  changed["algorithm"] = "nope";
  refused_with(malformed + "algorithm: ", with_settings(changed));
  refused_with("checkpoint.bin is corrupt: its header says algorithm rnd, its settings \"ns\"",
               [](Checkpoint& checkpoint) { checkpoint.algorithm = "rnd"; });
  changed = settings;
  changed["task"] = "hardmaze";
  refused_with("checkpoint.bin is corrupt: its header says task redarm, its settings \"hardmaze\"",
               with_settings(changed));
  EXPECT_EQ(run(resume).exit_code, 0);
}

TEST_F(RedarmCheckpoints, ResumeHoldsTheCheckpointToTheFoldersConfigJson) {
  const std::string arguments = "--budget 1500 --checkpoint-every 600 --threads 2";
  const fs::path ns = interrupted_run("ns", "--algo ns " + arguments);
  const fs::path serene = interrupted_run("serene", "--algo serene " + arguments);
  const std::string resume = "--resume " + ns.string() + " --threads 2";
  const std::string ns_checkpoint = slurp(ns / kCheckpointFileName), ns_config = slurp(ns / "config.json");

  // A checkpoint copied from another algorithm's folder.
  fs::copy_file(serene / kCheckpointFileName, ns / kCheckpointFileName, fs::copy_options::overwrite_existing);
  expect_refusal(resume, ns, "config.json disagrees with the checkpoint: algorithm (checkpoint: \"serene\", "
                             "config.json: \"ns\")");
  std::ofstream(ns / kCheckpointFileName, std::ios::binary) << ns_checkpoint;
  // An edited config.json.
  nlohmann::json edited = nlohmann::json::parse(ns_config);
  edited["seed"] = 7;
  std::ofstream(ns / "config.json") << edited.dump(2) << "\n";
  expect_refusal(resume, ns, "config.json disagrees with the checkpoint: seed (checkpoint: 1, config.json: 7)");
  // Missing or unreadable: written again from the checkpoint, as the run wrote it.
  for (const std::string& unreadable : {std::string(), std::string("{\"task\": "), std::string("[1, 2]\n")}) {
    SCOPED_TRACE(unreadable);
    fs::remove(ns / "config.json");
    if (!unreadable.empty()) std::ofstream(ns / "config.json") << unreadable;
    ASSERT_EQ(run(resume).exit_code, 0);
    EXPECT_EQ(slurp(ns / "config.json"), ns_config);
    keep_only_the_checkpoint(ns);
  }
}

TEST_F(RedarmCheckpoints, RefusesACheckpointOfAnotherTask) {
  const fs::path maze = dir_ / "maze";
  ASSERT_EQ(std::system((std::string(SERENE_HARDMAZE_BINARY) + " --algo ns --budget 300 --episode-steps 50 "
                         "--checkpoint-every 100 --out " + maze.string() + " >/dev/null")
                            .c_str()),
            0);
  keep_only_the_checkpoint(maze);
  expect_refusal("--resume " + maze.string(), maze, "holds a checkpoint of task hardmaze; this is serene_redarm");
}

TEST_F(RedarmCheckpoints, ARunKilledWithSigkillBetweenCheckpointsResumesToTheUninterruptedResult) {
  const std::vector<std::string> arguments = {"--algo", "ns", "--budget", "12000", "--seed", "2",
                                              "--episode-steps", "30", "--threads", "2"};
  const fs::path killed = dir_ / "killed", whole = dir_ / "whole";
  std::vector<std::string> checkpointed = arguments;
  for (const char* extra : {"--checkpoint-every", "2000", "--out"}) checkpointed.push_back(extra);
  checkpointed.push_back(killed.string());
  const pid_t child = serene::testing::spawn_child(SERENE_REDARM_BINARY, checkpointed);
  ASSERT_GT(child, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(killed / kCheckpointFileName) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // well past the checkpoint, before the next
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the run ended before it was killed";
  ASSERT_FALSE(fs::exists(killed / "summary.json"));
  const long at = checkpointed_evaluations(killed);
  EXPECT_GT(at, 0);
  EXPECT_LT(at, 12000);

  const Result resumed = run("--resume " + killed.string() + " --threads 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  std::string whole_arguments;
  for (const std::string& argument : arguments) whole_arguments += argument + " ";
  ASSERT_EQ(run(whole_arguments + "--out " + whole.string()).exit_code, 0);
  expect_same_results(results_of(killed), results_of(whole));
}

}  // namespace
}  // namespace serene
