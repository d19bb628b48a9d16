#include "experiment/task_binary.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "experiment/atomic_file.hpp"
#include "experiment/checkpoint_file.hpp"
#include "experiment/genome_file.hpp"
#include "experiment/journal_evaluator.hpp"
#include "experiment/metrics_log.hpp"
#include "experiment/output_dir.hpp"
#include "experiment/progress.hpp"
#include "experiment/run_files.hpp"

namespace serene {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Everything the shared flags resolve to.
struct CommonFlags {
  std::string algorithm = default_algorithm_name();
  long budget = 500000;
  int threads = 1;  // per rank; the default is the rank's share of its node's cores
  int ranks = 1;    // not a flag: the ranks the run's batches are spread over
  std::string out;
  bool overwrite = false;
  bool quiet = false;
  std::string eval;
  int episode_steps = 0;
  long metrics_every = 1000;
  long checkpoint_every = 0;  // 0: no checkpoints
  std::string resume;         // the run folder to continue
  AlgorithmSettings algo = settings_with_seed(1);
  PluginSettings own;  // every algorithm's own settings, bound to its flags
};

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

json row_json(const MetricsRow& row) {
  return {{"evaluations", row.evaluations},           {"coverage", row.coverage},
          {"uniformity", row.uniformity},             {"max_reward_per_area", row.max_reward},
          {"evals_exploration", row.evals_exploration}, {"evals_per_area", row.evals_area}};
}

json config_json(const CommonFlags& flags, const TaskBinding& task, const BatchEvaluator& evaluator) {
  const ProblemInfo& problem = evaluator.problem();
  json config = {{"task", task.name},
          {"algorithm", flags.algorithm},
          {"budget", flags.budget},
          {"seed", flags.algo.seed},
          {"threads", flags.threads},
          {"ranks", flags.ranks},
          {"episode_steps", flags.episode_steps},
          {"metrics_every", flags.metrics_every},
          {"algorithm_settings",
           {{"population", flags.algo.population},
            {"offspring_per_parent", flags.algo.offspring_per_parent},
            {"sigma", flags.algo.sigma},
            {"archive_additions", flags.algo.archive_additions},
            {"novelty_k", flags.algo.novelty_k}}},
          {"problem",
           {{"genome_size", problem.genome_size},
            {"bd_lower", problem.bd_lower},
            {"bd_upper", problem.bd_upper},
            {"reward_areas", problem.reward_areas}}},
          {"task_settings", task.describe()}};
  if (flags.checkpoint_every > 0) config["checkpoint_every"] = flags.checkpoint_every;
  find_algorithm(flags.algorithm).describe(flags.own, problem, config["algorithm_settings"]);
  return config;
}

void check_flags(const CommonFlags& flags) {
  if (flags.threads < 1) throw UsageError("--threads must be at least 1 (got " + std::to_string(flags.threads) + ")");
  if (flags.episode_steps < 1)
    throw UsageError("--episode-steps must be at least 1 (got " + std::to_string(flags.episode_steps) + ")");
  if (!flags.eval.empty()) return;
  if (flags.budget <= 0) throw UsageError("--budget must be a positive number of evaluations (got " +
                                          std::to_string(flags.budget) + ")");
  if (flags.metrics_every <= 0) throw UsageError("--metrics-every must be positive");
  if (flags.algo.population < 1) throw UsageError("--pop-size must be at least 1");
  if (flags.algo.offspring_per_parent < 1) throw UsageError("--offspring-per-parent must be at least 1");
  if (!(flags.algo.sigma > 0) || !std::isfinite(flags.algo.sigma)) throw UsageError("--sigma must be a positive number");
  if (flags.algo.archive_additions < 0) throw UsageError("--archive-additions must not be negative");
  if (flags.algo.novelty_k < 1) throw UsageError("--novelty-k must be at least 1");
  for (const AlgorithmBinding& binding : algorithm_bindings()) {
    try {
      binding.check(flags.own);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  }
}

int replay(const CommonFlags& flags, const TaskBinding& task, BatchEvaluator& evaluator) {
  check_output_file(flags.out, flags.overwrite);
  const GenomeMatrix genomes = read_genome_file(flags.eval, evaluator.problem().genome_size);
  Evaluations results;
  evaluator.evaluate(genomes, results);
  write_file_atomically(flags.out, replay_csv(results, evaluator.final_state_columns()));
  if (!flags.quiet)
    std::cout << "serene_" << task.name << ": replayed " << genomes.rows() << " genomes into " << flags.out << '\n';
  return 0;
}

// What a result depends on: config.json without the thread and rank counts.
json result_settings(json config) {
  config.erase("threads");
  config.erase("ranks");
  return config;
}

// "budget (checkpoint: 1000, now: 2000); ..." for every leaf setting that differs.
std::string settings_differences(const json& stored, const json& now) {
  const json stored_leaves = stored.flatten(), now_leaves = now.flatten();
  std::string differences;
  const auto add = [&](const std::string& pointer, const json& from, const json& to) {
    differences += (differences.empty() ? "" : "; ") + pointer.substr(1) + " (checkpoint: " +
                   (from.is_null() ? "unset" : from.dump()) + ", now: " + (to.is_null() ? "unset" : to.dump()) + ")";
  };
  for (const auto& [pointer, value] : stored_leaves.items())
    if (!now_leaves.contains(pointer) || now_leaves[pointer] != value)
      add(pointer, value, now_leaves.contains(pointer) ? now_leaves[pointer] : json());
  for (const auto& [pointer, value] : now_leaves.items())
    if (!stored_leaves.contains(pointer)) add(pointer, json(), value);
  return differences;
}

// Refuses to resume a run whose settings (flags given now, or this build's
// defaults) differ from those the checkpoint was written with.
void check_same_settings(const Checkpoint& checkpoint, const json& config, const std::string& dir) {
  json stored;
  try {
    stored = json::parse(checkpoint.settings);
  } catch (const json::exception&) {
    throw UsageError(dir + "/" + kCheckpointFileName + " is corrupt (its settings are not JSON)");
  }
  const std::string differences = settings_differences(stored, result_settings(config));
  if (!differences.empty()) throw UsageError("--resume " + dir + ": settings differ from the checkpoint's: " + differences);
}

int experiment(const CommonFlags& flags, const TaskBinding& task, BatchEvaluator& simulator,
               const std::vector<std::string>& arguments, std::optional<Checkpoint> resumed) {
  const std::string program = "serene_" + task.name;
  std::unique_ptr<Algorithm> algorithm;
  try {
    algorithm = find_algorithm(flags.algorithm).make(flags.algo, flags.own, simulator.problem().genome_size);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--algo: ") + error.what());
  }
  const json config = config_json(flags, task, simulator);
  const fs::path dir(flags.out);
  if (resumed) {
    check_same_settings(*resumed, config, flags.out);
    if (fs::exists(dir / "summary.json")) {
      std::cout << program << ": " << flags.out << " holds a finished run (summary.json); nothing to resume\n";
      return 0;
    }
    prepare_output_dir(flags.out, /*overwrite=*/true);  // proves it writable, removes nothing
    remove_abandoned_temporaries(flags.out);
  } else {
    prepare_output_dir(flags.out, flags.overwrite);
    // What an earlier run left must not make this one look finished or resumable.
    std::error_code ignored;
    fs::remove(dir / "summary.json", ignored);
    fs::remove(dir / kCheckpointFileName, ignored);
    write_file_atomically((dir / "config.json").string(), config.dump(2) + "\n");
  }

  // The journal is the checkpoint's payload: a resumed run starts with the
  // stored one and replays it, a fresh run starts empty.
  const bool checkpointing = flags.checkpoint_every > 0;
  Checkpoint checkpoint = resumed ? std::move(*resumed)
                                  : Checkpoint{task.name, flags.algorithm, result_settings(config).dump(), arguments,
                                               0.0, EvaluationJournal{}};
  JournalEvaluator journaled(simulator, checkpoint.journal, checkpoint.simulated_seconds);
  long checkpointed = checkpoint.journal.evaluations();
  const std::string checkpoint_path = (dir / kCheckpointFileName).string();
  const auto save_checkpoint_if_due = [&](long used) {
    if (!checkpointing || used / flags.checkpoint_every == checkpointed / flags.checkpoint_every) return false;
    checkpoint.simulated_seconds = journaled.simulated_seconds();
    write_checkpoint(checkpoint_path, checkpoint);
    checkpointed = used;
    return true;
  };

  const int areas = simulator.problem().reward_areas;
  EvaluationBudget budget(checkpointing ? journaled : simulator, flags.budget);
  MetricsLog metrics(simulator.problem(), flags.metrics_every);
  MetricsWriter metrics_writer((dir / "metrics.csv").string(), areas);
  ProgressLine progress(program + " " + flags.algorithm, !flags.quiet);
  const auto start = std::chrono::steady_clock::now();
  double replay_seconds = -1.0;
  BatchCallback after_batch([&](long used, long total) {
    progress.update(used, total);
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
    throw UsageError("--resume " + flags.out + ": " + error.what());
  }
  metrics.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();

  metrics_writer.write(metrics);
  json archives = json::object();
  for (const NamedArchive& archive : algorithm->archives()) {
    write_file_atomically((dir / (archive.name + ".csv")).string(), policies_csv(*archive.policies));
    const std::vector<long> counts = cell_counts(metrics.metrics().grid(), *archive.policies);
    archives[archive.name] = {{"size", archive.policies->size()},
                              {"coverage", coverage(counts)},
                              {"uniformity", uniformity(counts)}};
  }
  for (const NamedTable& table : algorithm->tables())
    write_file_atomically((dir / (table.name + ".csv")).string(), table_csv(table));
  const MetricsRow final_row = metrics.rows().back();
  json summary = row_json(final_row);
  if (!metrics.phase_names().empty()) {
    json phases = json::object();
    for (std::size_t p = 0; p < metrics.phase_names().size(); ++p)
      phases[metrics.phase_names()[p]] = final_row.evals_phase[p];
    summary["evals_per_phase"] = phases;
  }
  const std::vector<NamedValue> details = algorithm->summary();
  if (!details.empty()) {
    json values = json::object();
    for (const NamedValue& value : details) values[value.name] = value.value;
    summary["algorithm_summary"] = values;
  }
  summary["task"] = task.name;
  summary["algorithm"] = flags.algorithm;
  summary["seed"] = flags.algo.seed;
  summary["archives"] = archives;
  // Timing of this process; of a resumed run, the simulator time also counts
  // the journaled evaluations when they were first simulated, and the rate
  // counts only the evaluations simulated here.
  const long simulated_here = final_row.evaluations - journaled.replayed_evaluations();
  summary["wall_seconds"] = wall;
  summary["evaluation_seconds"] = checkpointing ? journaled.simulated_seconds() : budget.evaluation_seconds();
  summary["evaluations_per_second"] = wall > 0 ? simulated_here / wall : 0.0;
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");

  if (flags.quiet) return 0;
  std::cout << program << ": " << flags.algorithm << " ran " << final_row.evaluations << " evaluations in " << wall
            << " s (" << static_cast<long>(summary["evaluations_per_second"].get<double>())
            << " evals/s); coverage " << final_row.coverage << "; results in " << flags.out << '\n';
  if (journaled.replayed_evaluations() > 0)
    std::cout << program << ": resumed after " << journaled.replayed_evaluations()
              << " journaled evaluations, replayed in " << replay_seconds << " s\n";
  return 0;
}

// --resume DIR: reads DIR's checkpoint and parses the run's stored arguments
// again, followed by those given now, which win; so --threads may change and
// any other flag given must agree with the run's (experiment() compares the
// settings). Refuses, before touching anything, whatever cannot continue it.
Checkpoint prepare_resume(CLI::App& app, CommonFlags& flags, const TaskBinding& task,
                          const std::vector<std::string>& given) {
  const std::string dir = flags.resume;
  if (app.count("--overwrite")) throw UsageError("--resume continues the run in " + dir + "; it cannot take --overwrite");
  if (app.count("--eval")) throw UsageError("--resume continues a run; it cannot take --eval");
  std::error_code error;
  if (app.count("--out") && !fs::equivalent(flags.out, dir, error))
    throw UsageError("--resume continues the run in " + dir + "; --out " + flags.out + " names another folder");
  const std::string path = (fs::path(dir) / kCheckpointFileName).string();
  if (!fs::exists(path, error)) throw UsageError(dir + " holds no checkpoint (no " + path + ")");
  Checkpoint checkpoint;
  try {
    checkpoint = read_checkpoint(path);
  } catch (const CheckpointError& bad) {
    throw UsageError(bad.what());
  }
  if (checkpoint.task != task.name)
    throw UsageError(dir + " holds a checkpoint of task " + checkpoint.task + "; this is serene_" + task.name);
  if (app.count("--algo") && flags.algorithm != checkpoint.algorithm)
    throw UsageError(dir + " holds a checkpoint of algorithm " + checkpoint.algorithm + "; --algo " +
                     flags.algorithm + " was given");

  std::vector<std::string> arguments = checkpoint.arguments;
  arguments.insert(arguments.end(), given.begin(), given.end());
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
  for (CLI::Option* option : app.get_options()) option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& bad) {
    throw UsageError(path + ": its arguments do not parse in this build: " + bad.what());
  }
  flags.out = dir;
  return checkpoint;
}

}  // namespace

int run_task_binary(int argc, char** argv, const TaskBinding& task) {
  RankWorld world(argc, argv);
  return run_task(argc, argv, task, world);
}

int run_task(int argc, char** argv, const TaskBinding& task, const RankWorld& world) {
  const std::string program = "serene_" + task.name;
  CommonFlags flags;
  flags.episode_steps = task.default_episode_steps;
  flags.threads = world.threads_per_rank();
  flags.ranks = world.size();
  // Only rank 0 prints and writes; every way out of it releases the workers.
  // Every rank parses the same flags, so a worker usually fails its setup
  // just as rank 0 does; it then answers rank 0's batches with its error.
  const auto finish = [&](int code, const std::string& error) {
    if (!world.is_root()) {
      world.serve(nullptr, error);
      return 0;
    }
    if (!error.empty()) {
      std::cerr << program << ": error: " << error << '\n';
      world.error_line_printed();
    }
    world.stop_workers();
    return code;
  };

  CLI::App app{program + ": run a search algorithm on the " + task.name +
               " task, or replay genomes (--eval)."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  app.add_option("--algo", flags.algorithm, "Search algorithm: " + [] {
    std::string names;
    for (const std::string& n : algorithm_names()) names += (names.empty() ? "" : "|") + n;
    return names;
  }())->capture_default_str();
  app.add_option("--budget", flags.budget, "Evaluations to spend (the paper: 500000)")->capture_default_str();
  app.add_option("--seed", flags.algo.seed, "Seed of every random draw; one seed fixes a run")->capture_default_str();
  app.add_option("--threads", flags.threads,
                 "Threads that evaluate a batch, per MPI rank (default: all cores, shared among the ranks of a node)")
      ->capture_default_str();
  app.add_option("--out", flags.out,
                 "Run folder (experiment) or results CSV (with --eval); required but with --resume");
  app.add_flag("--overwrite", flags.overwrite, "Replace the results already in --out");
  app.add_flag("--quiet", flags.quiet, "No progress line and no closing line; errors are still printed");
  app.add_option("--eval", flags.eval,
                 "Replay mode: evaluate the genomes of this CSV (one per row, genes only, optional header)");
  app.add_option("--episode-steps", flags.episode_steps, "Steps of an episode")->capture_default_str();
  app.add_option("--metrics-every", flags.metrics_every, "A metrics.csv row every this many evaluations")
      ->capture_default_str();
  app.add_option("--checkpoint-every", flags.checkpoint_every,
                 "Save the run's state to --out/checkpoint.bin every N evaluations (default: never)")
      ->check(CLI::PositiveNumber);
  app.add_option("--resume", flags.resume,
                 "Continue the run in this folder from its checkpoint, with its own arguments "
                 "(--threads may change; other flags given must agree)");
  app.add_option("--pop-size", flags.algo.population, "Population size M (RND: genomes per generation)")
      ->capture_default_str();
  app.add_option("--offspring-per-parent", flags.algo.offspring_per_parent, "Offspring per parent m")
      ->capture_default_str();
  app.add_option("--sigma", flags.algo.sigma, "Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5)")
      ->capture_default_str();
  app.add_option("--archive-additions", flags.algo.archive_additions, "Policies added to the novelty archive per generation N_Q")
      ->capture_default_str();
  app.add_option("--novelty-k", flags.algo.novelty_k, "Nearest neighbours k of the novelty")->capture_default_str();
  for (const AlgorithmBinding& binding : algorithm_bindings()) binding.add_options(app, flags.own);
  if (task.add_options) task.add_options(app);

  try {
    app.parse(argc, argv);
    if (flags.out.empty() && flags.resume.empty()) throw CLI::RequiredError("--out");
  } catch (const CLI::CallForHelp&) {
    if (world.is_root()) std::cout << app.help();
    return finish(0, "");
  } catch (const CLI::ParseError& error) {
    return finish(2, error.what());
  }

  try {
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    std::optional<Checkpoint> resumed;
    if (!flags.resume.empty()) resumed = prepare_resume(app, flags, task, arguments);
    check_flags(flags);
    std::unique_ptr<BatchEvaluator> evaluator;
    try {
      evaluator = task.make_evaluator(TaskRuntime{flags.threads, flags.episode_steps, flags.algo.seed});
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
    if (!world.is_root()) {
      world.serve(evaluator.get(), "");
      return 0;
    }
    const std::unique_ptr<BatchEvaluator> spread = world.spread(*evaluator);
    BatchEvaluator& batches = spread ? *spread : *evaluator;
    return finish(flags.eval.empty() ? experiment(flags, task, batches, arguments, std::move(resumed))
                                     : replay(flags, task, batches),
                  "");
  } catch (const UsageError& error) {
    return finish(2, error.what());
  } catch (const std::exception& error) {
    return finish(1, error.what());
  }
}

nlohmann::json reward_areas_json(const std::vector<RewardArea>& areas, double centre, double scale) {
  nlohmann::json json = nlohmann::json::array();
  for (const RewardArea& area : areas)
    json.push_back({(area.x - centre) / scale, (area.y - centre) / scale, area.radius / scale});
  return json;
}

}  // namespace serene
