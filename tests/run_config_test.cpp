// RunConfig's config.json record reads back into the same configuration,
// for every algorithm and a task with a flag of its own: what --resume
// relies on to continue a run from its checkpoint.
#include <gtest/gtest.h>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "experiment/run/run_config.hpp"
#include "tasks/task_registry.hpp"

namespace serene {
namespace {

ProblemInfo arm_problem() {
  ProblemInfo problem;
  problem.genome_size = 20;
  return problem;
}

// config.json of the configuration these flags give.
nlohmann::json record_of(const TaskBinding& task, const std::vector<std::string>& flags) {
  RunConfig config = default_run_config(task, RankWorld());
  CLI::App app;
  add_run_options(app, config, task);
  std::vector<std::string> arguments(flags.rbegin(), flags.rend());
  app.parse(arguments);
  return config_json(config, task, arm_problem());
}

TEST(RunConfig, ItsConfigJsonReadsBackIntoTheSameConfiguration) {
  const TaskBinding task = make_task_binding("redarm");
  const ProblemInfo problem = arm_problem();
  for (const std::string& algorithm : algorithm_names()) {
    SCOPED_TRACE(algorithm);
    const nlohmann::json record = record_of(
        // Every setting off its default.
        task, {"--algo", algorithm, "--budget", "1234", "--seed", "9", "--episode-steps", "77", "--metrics-every", "50",
               "--checkpoint-every", "300", "--pop-size", "11", "--offspring-per-parent", "3", "--sigma", "0.25",
               "--archive-additions", "4", "--novelty-k", "7", "--chunk-size", "600", "--emitter-pop-size", "5",
               "--bootstrap-generations", "4", "--stagnation-window", "50", "--novelty-exclusion", "nearest",
               "--emitter-sigma-at", "bootstrap", "--emitter-sigma-scale", "distance", "--bootstrap-rule", "released", "--improvement-baseline", "birth",
               "--cmame-ranking", "released",
               "--me-initial", "30", "--me-batch", "40", "--cmame-emitters", "3", "--cmame-population", "9",
               "--cmame-sigma0", "0.3", "--reward-mode", "stop"});
    RunConfig read = default_run_config(task, RankWorld());
    read_result_settings(record, task, read);
    EXPECT_EQ(config_json(read, task, problem), record);
    EXPECT_NE(config_json(default_run_config(task, RankWorld()), task, problem), record);
  }
}

}  // namespace
}  // namespace serene
