#include "apps/campaign/run_command.hpp"

#include "cli/command_line.hpp"

namespace serene {

CampaignRun campaign_run(const RunSpec& run, const std::string& folder, RunFolderState state,
                         const RunResources& resources, const std::vector<std::string>& run_flags,
                         const TaskBinding& task) {
  // RankWorld(): the whole run here, even when the campaign itself runs under mpirun.
  CampaignRun result{default_run_config(task, RankWorld()), {}};
  RunConfig& config = result.config;
  config.threads = resources.threads;
  config.quiet = true;
  if (state == RunFolderState::resumable) {
    config.resume = folder;
    return result;
  }
  config.algorithm = run.algorithm;
  config.budget = run.budget;
  config.shared.seed = run.seed;
  config.out = folder;
  config.overwrite = state == RunFolderState::partial;
  config.checkpoint_every = resources.checkpoint_every;
  result.flags = run_flags;
  return result;
}

nlohmann::json check_run_flags(const TaskBinding& task, const std::vector<std::string>& flags) {
  RunConfig config = default_run_config(task, RankWorld());
  CLI::App app;
  add_run_options(app, config, task);
  try {
    parse_arguments(app, flags);
    check_run_config(config);
    task.make_evaluator(TaskRuntime{1, config.episode_steps, config.shared.seed, config.math}, config.own);
    return describe_task_settings(task, config.own);
  } catch (const CLI::CallForHelp&) {
    throw std::invalid_argument("run flags after --: --help is not a run flag");
  } catch (const std::exception& refused) {
    throw std::invalid_argument("run flags after --, for task " + task.name + ": " + refused.what());
  }
}

int run_in_process(const TaskBinding& task, const CampaignRun& run) {
  std::vector<std::string> command_line = {"serene_" + task.name};
  command_line.insert(command_line.end(), run.flags.begin(), run.flags.end());
  return run_task(task, run.config, command_line, RankWorld());
}

}  // namespace serene
