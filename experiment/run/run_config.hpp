#pragma once
// Everything one run of a task binary is set to: what its command line
// resolves to, or what serene_campaign fills in. config.json records it, and
// a checkpoint holds the same record, from which --resume takes it back.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "engine/plugin_settings.hpp"
#include "experiment/mpi/rank_world.hpp"
#include "experiment/task/task_binding.hpp"

namespace serene {

// More threads than this per rank only cost memory (a batch per thread) and
// time; a fixed bound, so that every rank of an MPI run agrees on it.
constexpr int kMaxThreads = 256;

struct RunConfig {
  std::string algorithm;
  long budget = 500000;
  int threads = 1;  // per rank
  int ranks = 1;    // not a flag: the ranks the run's batches are spread over
  std::string out;
  bool overwrite = false;
  bool quiet = false;
  double progress_every = 0.0;  // seconds between progress lines off a terminal; 0: none
  std::string eval;  // replay mode: the genomes to evaluate
  int episode_steps = 0;
  MathMode math = MathMode::exact;  // --math
  long metrics_every = 1000;
  long checkpoint_every = 0;  // 0: no checkpoints
  std::string resume;         // the run folder to continue
  AlgorithmSettings shared = settings_with_seed(1);  // the settings every algorithm shares
  PluginSettings own;  // the task's and every algorithm's own settings
};

// The defaults of `task` launched in `world` (threads: the rank's share of its node's cores).
RunConfig default_run_config(const TaskBinding& task, const RankWorld& world);

// The command line: every flag, the task's and every algorithm's included,
// bound to `config`, which must outlive `app`.
void add_run_options(CLI::App& app, RunConfig& config, const TaskBinding& task);

// The flags of the settings every algorithm shares (--pop-size, --sigma, ...),
// bound to `shared`; the Python module takes them as keyword arguments.
void add_shared_options(CLI::App& app, AlgorithmSettings& shared);

// The flags given on `app`'s command line that only a search reads (the
// algorithm, budget, seed, metrics, checkpoints and every algorithm's own
// settings; --seed too unless the task's evaluator draws from it): a replay
// (--eval) refuses them, having no use for them.
std::vector<std::string> given_search_flags(const CLI::App& app);

// Throws std::invalid_argument naming the flag of the first bad setting.
void check_shared_settings(const AlgorithmSettings& shared);
void check_run_config(const RunConfig& config);

// config.json: the settings as resolved for the task's problem.
nlohmann::json config_json(const RunConfig& config, const TaskBinding& task, const ProblemInfo& problem);
// Its parts a Python run records too: "algorithm_settings", the shared
// settings and the algorithm's own, and "problem".
nlohmann::json algorithm_settings_json(const std::string& algorithm, const AlgorithmSettings& shared,
                                       const PluginSettings& own, const ProblemInfo& problem);
nlohmann::json problem_json(const ProblemInfo& problem);
// What a result depends on: config.json without the thread and rank counts
// and the build's version and commit (a checkpoint holds this record; a run
// resumes, and is compared, whichever build wrote it).
nlohmann::json result_settings(nlohmann::json config);
// Refuses a config.json record (a checkpoint's settings) that is not shaped
// like this build's: not an object, an unknown algorithm, a field missing or
// of another JSON type than this build writes (the problem aside, which a
// resumed run compares with its task's). Throws std::invalid_argument naming
// the field.
void check_record_fields(const nlohmann::json& record, const TaskBinding& task);
// Sets `config`'s result settings (in place: options stay bound) to those
// of a config.json record; throws nlohmann::json::exception on a record that
// lacks one.
void read_result_settings(const nlohmann::json& record, const TaskBinding& task, RunConfig& config);

}  // namespace serene
