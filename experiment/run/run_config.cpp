#include "experiment/run/run_config.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/settings_schema.hpp"
#include "cli/named_option.hpp"
#include "cli/whole_number.hpp"
#include "experiment/run/version.hpp"

namespace serene {

using json = nlohmann::json;

RunConfig default_run_config(const TaskBinding& task, const RankWorld& world) {
  RunConfig config;
  config.algorithm = default_algorithm_name();
  config.episode_steps = task.default_episode_steps;
  config.threads = std::min(world.threads_per_rank(), kMaxThreads);
  config.ranks = world.size();
  return config;
}

namespace {
// The option group of the flags only a search reads.
const char* const kSearchFlags = "Search (not with --eval)";
}  // namespace

void add_shared_options(CLI::App& app, AlgorithmSettings& shared) {
  add_setting_options(app, shared_settings_schema(), shared);
}

void add_run_options(CLI::App& app, RunConfig& config, const TaskBinding& task) {
  // Every flag a replay has no use for goes in this group (a replay refuses
  // them all); those both modes read stay on `app`.
  CLI::App& search = *app.add_option_group(kSearchFlags);
  search.add_option("--algo", config.algorithm, "Search algorithm: " + [] {
    std::string names;
    for (const std::string& n : algorithm_names()) names += (names.empty() ? "" : "|") + n;
    return names;
  }())->capture_default_str();
  search.add_option("--budget", config.budget, "Evaluations to spend (the paper: 500000)")
      ->transform(whole_number_in(1L))
      ->capture_default_str();
  (task.evaluator_uses_seed ? app : search)
      .add_option("--seed", config.shared.seed, "Seed of every random draw; one seed fixes a run")
      ->transform(whole_number_in<std::uint64_t>(0))
      ->capture_default_str();
  app.add_option("--threads", config.threads,
                 "Threads that evaluate a batch, per MPI rank (default: all cores, shared among the ranks of a node)")
      ->transform(whole_number_in(1, kMaxThreads))
      ->capture_default_str();
  app.add_option("--out", config.out,
                 "Run folder (experiment) or results CSV (with --eval); required but with --resume");
  app.add_flag("--overwrite", config.overwrite, "Replace the results already in --out");
  app.add_flag("--quiet", config.quiet, "No progress line and no closing line; errors are still printed");
  app.add_option("--eval", config.eval,
                 "Replay mode: evaluate the genomes of this CSV (one per row, genes only, optional header)");
  app.add_option("--episode-steps", config.episode_steps, "Steps of an episode")
      ->transform(whole_number_in(1))
      ->capture_default_str();
  add_named_option(app, "--math", config.math, kMathModes,
                   "exp, sin and cos: exact (the C library's, the reference results) or fast (the project's own, "
                   "a few ulps off: other results; docs/development.md)");
  search.add_option("--progress-every", config.progress_every,
                    "Off a terminal (a log), a progress line every S seconds (default: none; on a terminal the "
                    "line is redrawn in place)");
  search.add_option("--metrics-every", config.metrics_every, "A metrics.csv row every this many evaluations")
      ->transform(whole_number_in(1L))
      ->capture_default_str();
  search.add_option("--checkpoint-every", config.checkpoint_every,
                    "Save the run's state to --out/checkpoint.bin every N evaluations (default: never)")
      ->transform(whole_number_in(1L));
  app.add_option("--resume", config.resume,
                 "Continue the run in this folder from its checkpoint, with its own settings "
                 "(--threads may change; other flags given must agree)");
  add_shared_options(search, config.shared);
  for (const AlgorithmBinding& binding : algorithm_bindings()) add_setting_options(search, binding.settings, config.own);
  add_setting_options(app, task.settings, config.own);
}

std::vector<std::string> given_search_flags(const CLI::App& app) {
  std::vector<std::string> given;
  for (const CLI::Option* option : app.get_option_group(kSearchFlags)->get_options())
    if (option->count() > 0) given.push_back(option->get_name());
  return given;
}

void check_shared_settings(const AlgorithmSettings& shared) { check_settings(shared_settings_schema(), shared); }

void check_run_config(const RunConfig& config) {
  const auto fail = [](const std::string& message) { throw std::invalid_argument(message); };
  if (config.threads < 1 || config.threads > kMaxThreads)
    fail("--threads must be in 1.." + std::to_string(kMaxThreads) + " (got " + std::to_string(config.threads) + ")");
  if (config.episode_steps < 1)
    fail("--episode-steps must be at least 1 (got " + std::to_string(config.episode_steps) + ")");
  if (!config.eval.empty()) return;
  if (config.budget <= 0)
    fail("--budget must be a positive number of evaluations (got " + std::to_string(config.budget) + ")");
  if (config.metrics_every <= 0) fail("--metrics-every must be positive");
  if (!(config.progress_every >= 0) || !std::isfinite(config.progress_every))
    fail("--progress-every must be a number of seconds >= 0");
  check_shared_settings(config.shared);
  for (const AlgorithmBinding& binding : algorithm_bindings()) check_algorithm_settings(binding, config.own);
}

json algorithm_settings_json(const std::string& algorithm, const AlgorithmSettings& shared, const PluginSettings& own,
                             const ProblemInfo& problem) {
  json settings = json::object();
  write_settings(shared_settings_schema(), shared, settings);
  describe_algorithm_settings(find_algorithm(algorithm), own, problem, settings);
  return settings;
}

json problem_json(const ProblemInfo& problem) {
  return {{"genome_size", problem.genome_size},
          {"bd_lower", problem.bd_lower},
          {"bd_upper", problem.bd_upper},
          {"reward_areas", problem.reward_areas}};
}

json config_json(const RunConfig& config, const TaskBinding& task, const ProblemInfo& problem) {
  json record = {{"task", task.name},
                 {"algorithm", config.algorithm},
                 {"budget", config.budget},
                 {"seed", config.shared.seed},
                 {"threads", config.threads},
                 {"ranks", config.ranks},
                 {"episode_steps", config.episode_steps},
                 {"metrics_every", config.metrics_every},
                 {"algorithm_settings", algorithm_settings_json(config.algorithm, config.shared, config.own, problem)},
                 {"problem", problem_json(problem)},
                 {"task_settings", describe_task_settings(task, config.own)}};
  record_build(record);
  if (config.checkpoint_every > 0) record["checkpoint_every"] = config.checkpoint_every;
  // Only when not the default: an exact run's config.json is what it was before the flag.
  if (config.math != MathMode::exact) record["math"] = name_of(kMathModes, config.math);
  return record;
}

json result_settings(json config) {
  config.erase("threads");
  config.erase("ranks");
  config.erase("version");
  config.erase("commit");
  return config;
}

namespace {

// A JSON value's type as config.json's reader sees it: a whole number, or any
// other number (a real setting also takes a whole number), or JSON's own type.
std::string kind_of(const json& value) {
  return value.is_number_integer() ? "whole number" : value.is_number() ? "number" : value.type_name();
}

// Whether a stored value may stand where this build's record has `shape`: a
// whole number where a whole number is read (1e308 would not fit), a number
// where a real is.
bool fits(const json& value, const json& shape) {
  if (shape.is_number_integer()) return value.is_number_integer();
  if (shape.is_number()) return value.is_number();
  return kind_of(value) == kind_of(shape);
}

}  // namespace

void check_record_fields(const json& record, const TaskBinding& task) {
  if (!record.is_object()) throw std::invalid_argument("not a JSON object (got " + kind_of(record) + ")");
  const json algorithm = record.value("algorithm", json());
  if (!algorithm.is_string()) throw std::invalid_argument("algorithm must be a string (got " + algorithm.dump() + ")");
  RunConfig reference;
  reference.algorithm = algorithm.get<std::string>();
  reference.checkpoint_every = 1;  // a checkpoint's record always has it
  try {
    find_algorithm(reference.algorithm);
  } catch (const std::invalid_argument& unknown) {
    throw std::invalid_argument("algorithm: " + std::string(unknown.what()));
  }
  json shape = result_settings(config_json(reference, task, ProblemInfo{}));
  shape.erase("problem");
  const json leaves = shape.flatten();
  for (const auto& leaf : leaves.items()) {
    // A list's length is the run's own (a task file's reward areas): the list
    // must be there, its items are the task's or algorithm's to check.
    json::json_pointer field;
    std::istringstream tokens(leaf.key().substr(1));  // our keys hold no '/' or '~' to unescape
    for (std::string token; std::getline(tokens, token, '/') && !shape.at(field).is_array();) field /= token;
    const std::string name = field.to_string().substr(1);
    if (!record.contains(field)) throw std::invalid_argument(name + " is missing");
    const json& value = record.at(field);
    if (!fits(value, shape.at(field)))
      throw std::invalid_argument(name + " must be a " + kind_of(shape.at(field)) + " (got " + value.dump() + ")");
  }
}

void read_result_settings(const json& record, const TaskBinding& task, RunConfig& config) {
  record.at("algorithm").get_to(config.algorithm);
  record.at("budget").get_to(config.budget);
  record.at("seed").get_to(config.shared.seed);
  record.at("episode_steps").get_to(config.episode_steps);
  record.at("metrics_every").get_to(config.metrics_every);
  config.checkpoint_every = record.value("checkpoint_every", 0L);
  config.math = value_named(kMathModes, record.value("math", name_of(kMathModes, MathMode::exact)), "math");
  const json& algorithm_settings = record.at("algorithm_settings");
  read_settings(shared_settings_schema(), algorithm_settings, config.shared);
  read_algorithm_settings(find_algorithm(config.algorithm), algorithm_settings, config.own);
  read_task_settings(task, record.at("task_settings"), config.own);
}

}  // namespace serene
