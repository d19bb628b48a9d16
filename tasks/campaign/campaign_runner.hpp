#pragma once
// Runs the share of a campaign's grid that falls to this worker, skipping the
// complete runs, resuming the checkpointed ones and restarting the partial
// ones, with one line on stdout per run.
#include <string>

#include "tasks/campaign/campaign_grid.hpp"

namespace serene {

enum class ParallelMode {
  runs,         // up to `threads` runs side by side, each on one thread
  evaluations,  // one run at a time, its batches on all `threads`
};

struct CampaignOptions {
  std::string out;
  ParallelMode mode = ParallelMode::runs;
  int threads = 1;
  long checkpoint_every = 0;  // 0: runs do not checkpoint
  int worker = 0;             // this process's share: runs_on_worker(i, worker, workers)
  int workers = 1;
};

// Returns the exit code: 0 when every run of the share is complete, 1 when a
// run failed (no new run starts after a failure; those in flight finish).
int run_campaign(const CampaignGrid& grid, const CampaignOptions& options);

}  // namespace serene
