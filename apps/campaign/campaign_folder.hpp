#pragma once
// The campaign folder DIR, its record DIR/campaign.json and its lock.
#include <string>

#include "apps/campaign/campaign_grid.hpp"
#include "apps/campaign/campaign_lock.hpp"

namespace serene {

// Where run `run` of a campaign in `out` lives: out/<task>/<algo>/seed_<s>.
std::string run_folder_path(const std::string& out, const RunSpec& run);

// Opens (or creates) the campaign folder, locks it (campaign_lock.hpp) and
// returns the lock with the grid to run:
// - no folder, or an empty one: a new campaign, recording `requested`;
// - a folder with campaign.json: reconcile(recorded, requested, extend),
//   recorded again if extended;
// - a non-empty folder without campaign.json: refused (not a campaign), with
//   nothing written in it; its campaign.lock alone does not count.
// Throws std::runtime_error with a one-line message.
struct OpenedCampaign {
  CampaignLock lock;
  CampaignGrid grid;
};
OpenedCampaign open_campaign_folder(const std::string& out, const CampaignGrid& requested, bool extend);

}  // namespace serene
