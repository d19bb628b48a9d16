#pragma once
// One run of a campaign as the task binary would run it, executed in this
// process through run_task().
#include <string>
#include <vector>

#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/run_folder.hpp"
#include "experiment/run/task_binary.hpp"

namespace serene {

struct RunResources {
  int threads = 1;            // threads of the run
  long checkpoint_every = 0;  // the run's checkpoint interval; 0: none
};

// What brings `folder` from `state` to complete: a fresh run, the same
// overwriting a partial folder, or the resumption of a checkpointed one
// (whose checkpoint holds the run's settings). `flags` are the grid's run
// flags, parsed over `config` as the binary parses its own; none for a
// resumption.
struct CampaignRun {
  RunConfig config;
  std::vector<std::string> flags;
};
CampaignRun campaign_run(const RunSpec& run, const std::string& folder, RunFolderState state,
                         const RunResources& resources, const std::vector<std::string>& run_flags,
                         const TaskBinding& task);

// Refuses run flags (those after --) that a run of `task` would refuse:
// parsed as serene_<task> parses them, checked, and the task's evaluator
// built (a --map or --model that cannot be read), before campaign.json
// records them. Throws std::invalid_argument naming the flag and the task.
// Returns the task's settings under them, as each run's config.json will
// record them (a task file's task, a map's content hash).
nlohmann::json check_run_flags(const TaskBinding& task, const std::vector<std::string>& flags);

// run_task() on it, as serene_<task> would run it; returns its exit code.
int run_in_process(const TaskBinding& task, const CampaignRun& run);

}  // namespace serene
