#pragma once
// Runs the share of a campaign's grid that falls to this worker, skipping the
// complete runs, resuming the checkpointed ones and restarting the partial
// ones, with one line on stdout per run.
#include <string>

#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/campaign_tally.hpp"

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
  int worker = 0;             // this process's share: runs_on_worker(i, worker, workers);
  int workers = 1;            // under MPI, worker = rank and workers = ranks
};

// Returns what became of the share's runs. After a failure no new run of the
// share starts; the runs in flight finish.
CampaignTally run_campaign(const CampaignGrid& grid, const CampaignOptions& options);

}  // namespace serene
