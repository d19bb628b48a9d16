#include "experiment/run/run_session.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "experiment/checkpoint/journal_evaluator.hpp"
#include "experiment/files/atomic_file.hpp"
#include "experiment/metrics/metrics_log.hpp"
#include "experiment/metrics/progress.hpp"
#include "experiment/output/output_dir.hpp"
#include "experiment/output/run_files.hpp"
#include "experiment/output/run_results.hpp"
#include "experiment/run/resume.hpp"
#include "experiment/run/usage_error.hpp"

namespace serene {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Writes metrics.csv at most every few seconds while a run goes on, so a
// long run that dies still leaves its curve so far.
class MetricsWriter {
 public:
  MetricsWriter(std::string path, int areas) : path_(std::move(path)), areas_(areas) {}
  void maybe_write(const MetricsLog& log) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(5)) return;
    write(log);
  }
  void write(const MetricsLog& log) {
    write_file_atomically(path_, metrics_csv(log.rows(), areas_, log.phase_names()));
    last_ = std::chrono::steady_clock::now();
  }

 private:
  std::string path_;
  int areas_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Calls back after every batch of the budget.
class BatchCallback : public BudgetObserver {
 public:
  explicit BatchCallback(std::function<void(long, long)> call) : call_(std::move(call)) {}
  void batch_evaluated(long used, long budget) override { call_(used, budget); }

 private:
  std::function<void(long, long)> call_;
};

}  // namespace

int run_session(const RunConfig& config, const TaskBinding& task, BatchEvaluator& simulator,
                std::optional<Checkpoint> resumed) {
  const std::string program = "serene_" + task.name;
  std::unique_ptr<Algorithm> algorithm;
  try {
    algorithm = find_algorithm(config.algorithm).make(config.shared, config.own, simulator.problem().genome_size);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--algo: ") + error.what());
  }
  json record;
  try {  // resolving the settings for the task checks them against its problem (the grid's size)
    record = config_json(config, task, simulator.problem());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
  const fs::path dir(config.out);
  std::optional<ExclusiveLock> folder_lock;  // held until the run's last file is written
  if (resumed) {
    check_same_settings(*resumed, record, config.out);
    const bool config_file_kept = config_file_agrees(*resumed, config.out);
    try {
      check_journal_outcomes(resumed->journal, simulator.problem(), config.budget);
    } catch (const std::invalid_argument& corrupt) {
      throw UsageError("--resume " + config.out + ": " + kCheckpointFileName + " is corrupt: " + corrupt.what());
    }
    if (fs::exists(dir / "summary.json")) {
      std::cout << program << ": " << config.out << " holds a finished run (summary.json); nothing to resume\n";
      return 0;
    }
    folder_lock.emplace(as_usage_error([&] { return lock_run_folder(config.out); }));
    // Proves it writable, removes nothing.
    as_usage_error([&] { prepare_output_dir(config.out, /*overwrite=*/true); });
    remove_abandoned_temporaries(config.out);
    if (!config_file_kept) write_file_atomically((dir / "config.json").string(), record.dump(2) + "\n");
  } else {
    as_usage_error([&] { prepare_output_dir(config.out, config.overwrite); });
    folder_lock.emplace(as_usage_error([&] { return lock_run_folder(config.out); }));
    // The commit point of --overwrite: the earlier run goes, this one's config.json replaces its.
    remove_earlier_run(config.out);
    write_file_atomically((dir / "config.json").string(), record.dump(2) + "\n");
  }

  // The journal is the checkpoint's payload: a resumed run starts with the
  // stored one and replays it, a fresh run starts empty.
  const bool checkpointing = config.checkpoint_every > 0;
  Checkpoint checkpoint = resumed ? std::move(*resumed)
                                  : Checkpoint{task.name, config.algorithm, result_settings(record).dump(), 0.0,
                                               EvaluationJournal{}};
  JournalEvaluator journaled(simulator, checkpoint.journal, checkpoint.simulated_seconds);
  long checkpointed = checkpoint.journal.evaluations();
  const std::string checkpoint_path = (dir / kCheckpointFileName).string();
  const auto save_checkpoint_if_due = [&](long used) {
    if (!checkpointing || used / config.checkpoint_every == checkpointed / config.checkpoint_every) return false;
    checkpoint.simulated_seconds = journaled.simulated_seconds();
    write_checkpoint(checkpoint_path, checkpoint);
    checkpointed = used;
    return true;
  };

  const int areas = simulator.problem().reward_areas;
  EvaluationBudget budget(checkpointing ? journaled : simulator, config.budget);
  MetricsLog metrics(simulator.problem(), config.metrics_every, algorithm.get());
  MetricsWriter metrics_writer((dir / "metrics.csv").string(), areas);
  ProgressLine progress(program + " " + config.algorithm, !config.quiet, config.progress_every);
  const auto start = std::chrono::steady_clock::now();
  double replay_seconds = -1.0;
  BatchCallback after_batch([&](long used, long total) {
    progress.update(used, total, [&] { return metrics.row(); });
    if (journaled.replaying()) return;  // what the journal replays is on disk already
    if (replay_seconds < 0)
      replay_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (save_checkpoint_if_due(used))
      metrics_writer.write(metrics);
    else
      metrics_writer.maybe_write(metrics);
  });
  budget.add_observer(metrics);
  budget.add_observer(after_batch);
  try {
    algorithm->run(budget);
    if (journaled.replaying()) throw JournalMismatch("checkpoint does not match this run/build: the run ended early");
  } catch (const JournalMismatch& error) {
    throw UsageError("--resume " + config.out + ": " + error.what());
  }
  metrics.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();

  metrics_writer.write(metrics);
  json summary = results_summary(metrics, *algorithm, write_archives_and_tables(config.out, *algorithm, metrics));
  const MetricsRow final_row = metrics.rows().back();
  summary["task"] = task.name;
  summary["algorithm"] = config.algorithm;
  summary["seed"] = config.shared.seed;
  // Timing of this process; of a resumed run, the simulator time also counts
  // the journaled evaluations when they were first simulated, and the rate
  // counts only the evaluations simulated here.
  const long simulated_here = final_row.evaluations - journaled.replayed_evaluations();
  summary["wall_seconds"] = wall;
  summary["evaluation_seconds"] = checkpointing ? journaled.simulated_seconds() : budget.evaluation_seconds();
  summary["evaluations_per_second"] = wall > 0 ? simulated_here / wall : 0.0;
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");

  if (config.quiet) return 0;
  std::cout << program << ": " << config.algorithm << " ran " << final_row.evaluations << " evaluations in " << wall
            << " s (" << static_cast<long>(summary["evaluations_per_second"].get<double>())
            << " evals/s); coverage " << final_row.coverage << "; results in " << config.out << '\n';
  if (journaled.replayed_evaluations() > 0)
    std::cout << program << ": resumed after " << journaled.replayed_evaluations()
              << " journaled evaluations, replayed in " << replay_seconds << " s\n";
  return 0;
}

}  // namespace serene
