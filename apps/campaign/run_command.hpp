#pragma once
// One run of a campaign as a task-binary command line, executed in this
// process through run_task_binary().
#include <string>
#include <vector>

#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/run_folder.hpp"
#include "experiment/task_binary.hpp"

namespace serene {

struct RunResources {
  int threads = 1;            // --threads of the run
  long checkpoint_every = 0;  // --checkpoint-every of the run; 0: not passed
};

// The arguments (without the program name) that bring `folder` from `state`
// to complete: a fresh run, the same with --overwrite for a partial folder,
// or --resume for a checkpointed one (the checkpoint holds the run's flags).
std::vector<std::string> run_arguments(const RunSpec& run, const std::string& folder, RunFolderState state,
                                       const RunResources& resources, const std::vector<std::string>& extra);

// run_task_binary() on these arguments, as serene_<task> would run them;
// returns its exit code.
int run_in_process(const TaskBinding& task, const std::vector<std::string>& arguments);

}  // namespace serene
