#include "apps/campaign/run_command.hpp"

namespace serene {

std::vector<std::string> run_arguments(const RunSpec& run, const std::string& folder, RunFolderState state,
                                       const RunResources& resources, const std::vector<std::string>& extra) {
  const std::vector<std::string> common = {"--threads", std::to_string(resources.threads), "--quiet"};
  std::vector<std::string> arguments;
  if (state == RunFolderState::resumable) {
    arguments = {"--resume", folder};
    arguments.insert(arguments.end(), common.begin(), common.end());
    return arguments;
  }
  arguments = {"--algo", run.algorithm, "--budget", std::to_string(run.budget), "--seed", std::to_string(run.seed),
               "--out", folder};
  arguments.insert(arguments.end(), common.begin(), common.end());
  if (state == RunFolderState::partial) arguments.push_back("--overwrite");
  if (resources.checkpoint_every > 0) {
    arguments.push_back("--checkpoint-every");
    arguments.push_back(std::to_string(resources.checkpoint_every));
  }
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

int run_in_process(const TaskBinding& task, const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {"serene_" + task.name};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  // RankWorld(): the whole run here, even when the campaign itself runs under mpirun.
  return run_task(static_cast<int>(words.size()), argv.data(), task, RankWorld());
}

}  // namespace serene
