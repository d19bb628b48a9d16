#pragma once
// What a campaign did with its runs, per worker and summed over the MPI
// ranks for the closing line that rank 0 prints.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace serene {

struct CampaignTally {
  std::size_t runs = 0;             // in the share
  std::size_t done = 0;             // run to the end by this invocation (fresh, restarted or resumed)
  std::size_t skipped = 0;          // complete already
  std::vector<std::string> failed;  // "redarm ns seed 2", in the order they failed

  // Never started because their worker stopped after a failure.
  std::size_t not_started() const { return runs - done - skipped - failed.size(); }
};

// The ranks' tallies as one (failed runs by rank, then in order).
CampaignTally sum_tallies(const std::vector<CampaignTally>& tallies);

// "8 runs over 2 ranks: 5 done, 3 skipped" (with "1 failed, 2 not started"
// when there are any); "over 2 ranks" only when ranks > 1.
std::string describe_tally(const CampaignTally& tally, int ranks);

// For gathering over the ranks.
nlohmann::json tally_json(const CampaignTally& tally);
CampaignTally tally_from_json(const nlohmann::json& record);

}  // namespace serene
