#include "tasks/experiment/task_binary.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "algorithms/bd_grid.hpp"
#include "algorithms/registry.hpp"
#include "algorithms/stagnation.hpp"
#include "engine/parallel.hpp"
#include "tasks/experiment/atomic_file.hpp"
#include "tasks/experiment/genome_file.hpp"
#include "tasks/experiment/output_dir.hpp"
#include "tasks/experiment/progress.hpp"
#include "tasks/experiment/run_files.hpp"

namespace serene {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Everything the shared flags resolve to.
struct CommonFlags {
  std::string algorithm = "serene";
  long budget = 500000;
  int threads = available_cores();
  std::string out;
  bool overwrite = false;
  bool quiet = false;
  std::string eval;
  int episode_steps = 0;
  long metrics_every = 1000;
  AlgorithmSettings algo = settings_with_seed(1);
  std::string novelty_exclusion = "identity";  // resolved into algo.serene
};

// Writes metrics.csv at most every few seconds while a run goes on, so a
// long run that dies still leaves its curve so far.
class MetricsWriter {
 public:
  MetricsWriter(std::string path, int areas) : path_(std::move(path)), areas_(areas) {}
  void maybe_write(const EvaluationBudget& budget) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(5)) return;
    write(budget);
  }
  void write(const EvaluationBudget& budget) {
    write_file_atomically(path_, metrics_csv(budget.rows(), areas_, budget.phase_names()));
    last_ = std::chrono::steady_clock::now();
  }

 private:
  std::string path_;
  int areas_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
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
  if (flags.algorithm == "serene") {
    const SereneSettings& serene = flags.algo.serene;
    config["algorithm_settings"]["serene"] = {
        {"chunk", serene.chunk},
        {"emitter_population", serene.emitter_population},
        {"bootstrap_generations", serene.bootstrap_generations},
        {"stagnation_window", serene.stagnation_window > 0
                                  ? serene.stagnation_window
                                  : stagnation_window(problem.genome_size, serene.emitter_population)},
        {"novelty_exclusion", flags.novelty_exclusion}};
  }
  if (flags.algorithm == "me" || flags.algorithm == "cmame") {
    const MapElitesSettings& map_elites = flags.algo.map_elites;
    config["algorithm_settings"]["map_elites"] = {{"grid_cells_per_axis", kGridCells},
                                                  {"initial", map_elites.initial}};
    if (flags.algorithm == "me") config["algorithm_settings"]["map_elites"]["batch"] = map_elites.batch;
  }
  if (flags.algorithm == "cmame") {
    const CmaMeSettings& cma_me = flags.algo.cma_me;
    config["algorithm_settings"]["cma_me"] = {
        {"emitters", cma_me.emitters}, {"population", cma_me.population}, {"sigma0", cma_me.sigma0}};
  }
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
  const SereneSettings& serene = flags.algo.serene;
  if (serene.chunk < 3) throw UsageError("--chunk-size must be at least 3 (a third of it goes to the bootstrap)");
  if (serene.emitter_population < 1) throw UsageError("--emitter-pop-size must be at least 1");
  if (serene.bootstrap_generations < 2) throw UsageError("--bootstrap-generations must be at least 2");
  if (serene.stagnation_window != 0 && serene.stagnation_window < 2 * kStagnationEnds)
    throw UsageError("--stagnation-window must be 0 (the paper's formula) or at least " +
                     std::to_string(2 * kStagnationEnds));
  if (flags.algo.map_elites.initial < 1) throw UsageError("--me-initial must be at least 1");
  if (flags.algo.map_elites.batch < 1) throw UsageError("--me-batch must be at least 1");
  const CmaMeSettings& cma_me = flags.algo.cma_me;
  if (cma_me.emitters < 1) throw UsageError("--cmame-emitters must be at least 1");
  if (cma_me.population < 2) throw UsageError("--cmame-population must be at least 2");
  if (!(cma_me.sigma0 > 0) || !std::isfinite(cma_me.sigma0))
    throw UsageError("--cmame-sigma0 must be a positive number");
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

int experiment(const CommonFlags& flags, const TaskBinding& task, BatchEvaluator& evaluator) {
  std::unique_ptr<Algorithm> algorithm;
  try {
    algorithm = make_algorithm(flags.algorithm, flags.algo, evaluator.problem().genome_size);
  } catch (const std::invalid_argument& error) {
    throw UsageError(std::string("--algo: ") + error.what());
  }
  prepare_output_dir(flags.out, flags.overwrite);
  const fs::path dir(flags.out);
  write_file_atomically((dir / "config.json").string(), config_json(flags, task, evaluator).dump(2) + "\n");

  const int areas = evaluator.problem().reward_areas;
  EvaluationBudget budget(evaluator, flags.budget, flags.metrics_every);
  MetricsWriter metrics_writer((dir / "metrics.csv").string(), areas);
  ProgressLine progress("serene_" + task.name + " " + flags.algorithm, !flags.quiet);
  budget.on_progress = [&](long used, long total) {
    progress.update(used, total);
    metrics_writer.maybe_write(budget);
  };
  const auto start = std::chrono::steady_clock::now();
  algorithm->run(budget);
  budget.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();

  metrics_writer.write(budget);
  json archives = json::object();
  for (const NamedArchive& archive : algorithm->archives()) {
    write_file_atomically((dir / (archive.name + ".csv")).string(), policies_csv(*archive.policies));
    const std::vector<long> counts = cell_counts(budget.metrics().grid(), *archive.policies);
    archives[archive.name] = {{"size", archive.policies->size()},
                              {"coverage", coverage(counts)},
                              {"uniformity", uniformity(counts)}};
  }
  for (const NamedTable& table : algorithm->tables())
    write_file_atomically((dir / (table.name + ".csv")).string(), table_csv(table));
  const MetricsRow final_row = budget.rows().back();
  json summary = row_json(final_row);
  if (!budget.phase_names().empty()) {
    json phases = json::object();
    for (std::size_t p = 0; p < budget.phase_names().size(); ++p) phases[budget.phase_names()[p]] = final_row.evals_phase[p];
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
  summary["wall_seconds"] = wall;
  summary["evaluation_seconds"] = budget.evaluation_seconds();
  summary["evaluations_per_second"] = wall > 0 ? final_row.evaluations / wall : 0.0;
  write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");

  if (flags.quiet) return 0;
  std::cout << "serene_" << task.name << ": " << flags.algorithm << " ran " << final_row.evaluations
            << " evaluations in " << wall << " s (" << static_cast<long>(summary["evaluations_per_second"].get<double>())
            << " evals/s); coverage " << final_row.coverage << "; results in " << flags.out << '\n';
  return 0;
}

}  // namespace

int run_task_binary(int argc, char** argv, const TaskBinding& task) {
  const std::string program = "serene_" + task.name;
  CommonFlags flags;
  flags.episode_steps = task.default_episode_steps;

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
  app.add_option("--threads", flags.threads, "Threads that evaluate a batch (default: all cores)")->capture_default_str();
  app.add_option("--out", flags.out,
                 "Run folder (experiment) or results CSV (with --eval)")->required();
  app.add_flag("--overwrite", flags.overwrite, "Replace the results already in --out");
  app.add_flag("--quiet", flags.quiet, "No progress line and no closing line; errors are still printed");
  app.add_option("--eval", flags.eval,
                 "Replay mode: evaluate the genomes of this CSV (one per row, genes only, optional header)");
  app.add_option("--episode-steps", flags.episode_steps, "Steps of an episode")->capture_default_str();
  app.add_option("--metrics-every", flags.metrics_every, "A metrics.csv row every this many evaluations")
      ->capture_default_str();
  app.add_option("--pop-size", flags.algo.population, "Population size M (RND: genomes per generation)")
      ->capture_default_str();
  app.add_option("--offspring-per-parent", flags.algo.offspring_per_parent, "Offspring per parent m")
      ->capture_default_str();
  app.add_option("--sigma", flags.algo.sigma, "Gaussian mutation sigma (the released code: 0.05, the paper's appendix: 0.5)")
      ->capture_default_str();
  app.add_option("--archive-additions", flags.algo.archive_additions, "Policies added to the novelty archive per generation N_Q")
      ->capture_default_str();
  app.add_option("--novelty-k", flags.algo.novelty_k, "Nearest neighbours k of the novelty")->capture_default_str();
  app.add_option("--chunk-size", flags.algo.serene.chunk, "SERENE: evaluations K of one exploration or exploitation phase")
      ->capture_default_str();
  app.add_option("--emitter-pop-size", flags.algo.serene.emitter_population, "SERENE: emitter population M_E")
      ->capture_default_str();
  app.add_option("--bootstrap-generations", flags.algo.serene.bootstrap_generations,
                 "SERENE: generations lambda of an emitter's bootstrap, the initial population included")
      ->capture_default_str();
  app.add_option("--stagnation-window", flags.algo.serene.stagnation_window,
                 "SERENE: generations B of an emitter's stagnation window; 0: 120 + 20 n / M_E (n: genome size)")
      ->capture_default_str();
  app.add_option("--novelty-exclusion", flags.novelty_exclusion,
                 "SERENE: novelty of a point outside the reference set; identity: all its neighbours count (SPEC), "
                 "nearest: the nearest one is dropped (the released code)")
      ->check(CLI::IsMember({"identity", "nearest"}))
      ->capture_default_str();
  app.add_option("--me-initial", flags.algo.map_elites.initial,
                 "ME and CMA-ME: random N(0, 1) genomes that seed the grid")
      ->capture_default_str();
  app.add_option("--me-batch", flags.algo.map_elites.batch,
                 "ME: children per batch, each a --sigma mutation of a uniformly drawn elite")
      ->capture_default_str();
  app.add_option("--cmame-emitters", flags.algo.cma_me.emitters, "CMA-ME: optimizing emitters")
      ->capture_default_str();
  app.add_option("--cmame-population", flags.algo.cma_me.population,
                 "CMA-ME: population lambda of each emitter's CMA-ES")
      ->capture_default_str();
  app.add_option("--cmame-sigma0", flags.algo.cma_me.sigma0, "CMA-ME: CMA-ES step size at each emitter (re)start")
      ->capture_default_str();
  if (task.add_options) task.add_options(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& error) {
    std::cerr << program << ": error: " << error.what() << '\n';
    return 2;
  }

  flags.algo.serene.novelty_exclusion =
      flags.novelty_exclusion == "nearest" ? NoveltyExclusion::nearest : NoveltyExclusion::identity;
  try {
    check_flags(flags);
    std::unique_ptr<BatchEvaluator> evaluator;
    try {
      evaluator = task.make_evaluator(TaskRuntime{flags.threads, flags.episode_steps, flags.algo.seed});
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
    return flags.eval.empty() ? experiment(flags, task, *evaluator) : replay(flags, task, *evaluator);
  } catch (const UsageError& error) {
    std::cerr << program << ": error: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << program << ": error: " << error.what() << '\n';
    return 1;
  }
}

}  // namespace serene
