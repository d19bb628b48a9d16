#include "experiment/task_binary.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "experiment/atomic_file.hpp"
#include "experiment/checkpoint_file.hpp"
#include "experiment/command_line.hpp"
#include "experiment/csv.hpp"
#include "experiment/error_line.hpp"
#include "experiment/journal_evaluator.hpp"
#include "experiment/metrics_log.hpp"
#include "experiment/output_dir.hpp"
#include "experiment/progress.hpp"
#include "experiment/replay.hpp"
#include "experiment/run_files.hpp"
#include "experiment/run_results.hpp"
#include "experiment/settings_differences.hpp"
#include "experiment/version.hpp"

namespace serene {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// Bad input, found before any work: exit code 2 (a failure while running: 1).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What `check` throws (a bad setting, map or genome file, an --out that must
// not be written) is bad input.
template <class Check>
auto as_usage_error(Check&& check) {
  try {
    return check();
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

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

// A replay given a flag only a search reads would silently ignore it.
void refuse_search_flags(const CLI::App& app) {
  std::string given;
  for (const std::string& flag : given_search_flags(app)) given += (given.empty() ? "" : ", ") + flag;
  if (!given.empty()) throw UsageError("--eval replays the genomes as given; only a search reads " + given);
}

int replay(const RunConfig& config, const TaskBinding& task, BatchEvaluator& evaluator) {
  const std::string out = as_usage_error([&] { return check_output_file(config.out, config.overwrite); });
  std::size_t replayed = 0;
  try {
    replayed = replay_genome_file(config.eval, evaluator, out);
  } catch (const BadInputFile& error) {
    throw UsageError(error.what());
  }
  if (!config.quiet)
    std::cout << "serene_" << task.name << ": replayed " << replayed << " genomes into " << config.out << '\n';
  return 0;
}

// The checkpoint's settings, as JSON.
json stored_settings(const Checkpoint& checkpoint, const std::string& dir) {
  try {
    return json::parse(checkpoint.settings);
  } catch (const json::exception&) {
    throw UsageError(dir + "/" + kCheckpointFileName + " is corrupt (its settings are not JSON)");
  }
}

// Refuses to resume a run whose settings (flags given now, or this build's
// defaults) differ from those the checkpoint was written with.
void check_same_settings(const Checkpoint& checkpoint, const json& config, const std::string& dir) {
  const std::string differences =
      settings_differences(stored_settings(checkpoint, dir), result_settings(config), "checkpoint", "now");
  if (!differences.empty()) throw UsageError("--resume " + dir + ": settings differ from the checkpoint's: " + differences);
}

// Whether DIR/config.json can stay as it is. One that is readable (a JSON
// object) must record the checkpoint's run: if not, the folder mixes two runs
// and the resume is refused. A missing or unreadable one is written again
// from the checkpoint (false).
bool config_file_agrees(const Checkpoint& checkpoint, const std::string& dir) {
  std::ifstream in(fs::path(dir) / "config.json");
  const json file = in ? json::parse(in, nullptr, false) : json();
  if (!file.is_object()) return false;
  const std::string differences =
      settings_differences(stored_settings(checkpoint, dir), result_settings(file), "checkpoint", "config.json");
  if (!differences.empty())
    throw UsageError("--resume " + dir + ": config.json disagrees with the checkpoint: " + differences);
  return true;
}

int experiment(const RunConfig& config, const TaskBinding& task, BatchEvaluator& simulator,
               std::optional<Checkpoint> resumed) {
  const std::string program = "serene_" + task.name;
  std::unique_ptr<Algorithm> algorithm;
  try {
    algorithm = find_algorithm(config.algorithm).make(config.search, config.own, simulator.problem().genome_size);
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
  summary["seed"] = config.search.seed;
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

// --resume DIR: reads DIR's checkpoint, takes the run's settings from it and
// parses the command line over them again, so that the flags given now win:
// --threads may change, and any other flag given must agree with the run's
// (experiment() compares the settings). Refuses, before touching anything,
// whatever cannot continue it.
Checkpoint prepare_resume(CLI::App& app, RunConfig& config, const TaskBinding& task,
                          const std::vector<std::string>& command_line) {
  const std::string dir = config.resume;
  if (config.overwrite) throw UsageError("--resume continues the run in " + dir + "; it cannot take --overwrite");
  if (!config.eval.empty()) throw UsageError("--resume continues a run; it cannot take --eval");
  std::error_code error;
  if (!config.out.empty() && !fs::equivalent(config.out, dir, error))
    throw UsageError("--resume continues the run in " + dir + "; --out " + config.out + " names another folder");
  const std::string path = (fs::path(dir) / kCheckpointFileName).string();
  if (!fs::exists(path, error)) throw UsageError(dir + " holds no checkpoint (no " + path + ")");
  Checkpoint checkpoint;
  try {
    checkpoint = read_checkpoint(path, task.bd_dims);
  } catch (const CheckpointError& bad) {
    throw UsageError(bad.what());
  }
  if (checkpoint.task != task.name)
    throw UsageError(dir + " holds a checkpoint of task " + checkpoint.task + "; this is serene_" + task.name);
  if (app.count("--algo") && config.algorithm != checkpoint.algorithm)
    throw UsageError(dir + " holds a checkpoint of algorithm " + checkpoint.algorithm + "; --algo " +
                     config.algorithm + " was given");

  const json settings = stored_settings(checkpoint, dir);
  try {
    check_record_fields(settings, task);
  } catch (const std::invalid_argument& bad) {
    throw UsageError(path + " is corrupt: its settings: " + bad.what());
  }
  // The header names the run as its settings do (the settings are what runs).
  const auto check_header = [&](const char* field, const std::string& header) {
    if (settings.at(field) != header)
      throw UsageError(path + " is corrupt: its header says " + field + " " + header + ", its settings " +
                       settings.at(field).dump());
  };
  check_header("task", checkpoint.task);
  check_header("algorithm", checkpoint.algorithm);
  try {
    read_result_settings(settings, task, config);
  } catch (const json::exception& bad) {
    throw UsageError(path + ": its settings do not fit this build: " + bad.what());
  } catch (const std::invalid_argument& bad) {
    throw UsageError(path + ": its settings do not fit this build: " + bad.what());
  }
  parse_arguments(app, {command_line.begin() + 1, command_line.end()});  // parsed once already: it cannot fail now
  config.out = dir;
  return checkpoint;
}

}  // namespace

int run_task_binary(int argc, char** argv, const TaskBinding& task) {
  RankWorld world(argc, argv);
  return run_task(task, default_run_config(task, world), std::vector<std::string>(argv, argv + argc), world);
}

int run_task(const TaskBinding& task, RunConfig config, const std::vector<std::string>& command_line,
             const RankWorld& world) {
  const std::string program = "serene_" + task.name;
  // Only rank 0 prints and writes; every way out of it releases the workers.
  // Every rank parses the same flags, so a worker usually fails its setup
  // just as rank 0 does; it then answers rank 0's batches with its error.
  const auto finish = [&](int code, const std::string& error) {
    if (!world.is_root()) {
      world.serve(nullptr, error);
      return 0;
    }
    if (!error.empty()) {
      std::cerr << error_line(program, error) << '\n';
      world.error_line_printed();
    }
    world.stop_workers();
    return code;
  };

  CLI::App app{program + ": run a search algorithm on the " + task.name +
               " task, or replay genomes (--eval)."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.set_version_flag("--version", version_line(program), "Print the version (and the build's git commit) and exit");
  add_run_options(app, config, task);
  try {
    app.name(command_line.front());
    parse_arguments(app, {command_line.begin() + 1, command_line.end()});
    if (config.out.empty() && config.resume.empty()) throw CLI::RequiredError("--out");
  } catch (const CLI::CallForHelp&) {
    if (world.is_root()) std::cout << app.help();
    return finish(0, "");
  } catch (const CLI::CallForVersion& version) {
    if (world.is_root()) std::cout << version.what() << '\n';
    return finish(0, "");
  } catch (const CLI::ParseError& error) {
    return finish(2, error.what());
  }

  try {
    std::optional<Checkpoint> resumed;
    if (!config.resume.empty()) resumed = prepare_resume(app, config, task, command_line);
    if (!config.eval.empty()) refuse_search_flags(app);
    as_usage_error([&] { check_run_config(config); });
    const std::unique_ptr<BatchEvaluator> evaluator = as_usage_error([&] {
      const TaskRuntime runtime{config.threads, config.episode_steps, config.search.seed, config.math};
      return task.make_evaluator(runtime, config.own);
    });
    if (evaluator->problem().bd_dims() != task.bd_dims)
      throw std::logic_error("serene_" + task.name + ": the task's binding and its evaluator disagree on bd_dims");
    if (!world.is_root()) {
      world.serve(evaluator.get(), "");
      return 0;
    }
    const std::unique_ptr<BatchEvaluator> spread = world.spread(*evaluator);
    BatchEvaluator& batches = spread ? *spread : *evaluator;
    return finish(config.eval.empty() ? experiment(config, task, batches, std::move(resumed))
                                      : replay(config, task, batches),
                  "");
  } catch (const UsageError& error) {
    return finish(2, error.what());
  } catch (const std::exception& error) {
    return finish(1, error.what());
  }
}

}  // namespace serene
