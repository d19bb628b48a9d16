#pragma once
// The command line every task binary shares: experiment mode (--algo ...
// --out DIR) and replay mode (--eval GENOMES.csv --out RESULTS.csv). A task
// binary only says how to build its evaluator and which flags of its own it has.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/evaluation.hpp"
#include "engine/reward_areas.hpp"
#include "experiment/rank_world.hpp"

namespace serene {

// Settings the driver resolves for every task.
struct TaskRuntime {
  int threads = 1;
  int episode_steps = 0;
  std::uint64_t seed = 1;  // --seed, for tasks with random draws of their own
};

struct TaskBinding {
  std::string name;  // "redarm": the binary is serene_<name>
  int default_episode_steps = 0;
  // Registers the task's own flags (their values live in the caller).
  std::function<void(CLI::App&)> add_options;
  // The task's resolved settings and constants, for config.json.
  std::function<nlohmann::json()> describe;
  // Builds the evaluator; may throw std::invalid_argument on bad task flags.
  std::function<std::unique_ptr<BatchEvaluator>(const TaskRuntime&)> make_evaluator;
};

// Parses the command line, runs, and returns the process exit code: 0 on
// success, 2 on a usage error, 1 on a failure while running. Every error is
// one line on stderr: "serene_<task>: error: ...". Started by an MPI
// launcher, it spreads the run's batches over the ranks (RankWorld).
int run_task_binary(int argc, char** argv, const TaskBinding& task);

// A task's reward areas for config.json (plots draw them over the BD): each
// [x, y, radius] in BD units, (world - centre) / scale for the centre and
// (radius / scale) for the radius.
nlohmann::json reward_areas_json(const std::vector<RewardArea>& areas, double centre = 0.0, double scale = 1.0);

// The same over a given world; RankWorld() runs the whole run in this
// process whatever the launch (one run per rank of a campaign).
int run_task(int argc, char** argv, const TaskBinding& task, const RankWorld& world);

}  // namespace serene
