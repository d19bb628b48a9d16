#include "apps/campaign/campaign_tally.hpp"

namespace serene {

CampaignTally sum_tallies(const std::vector<CampaignTally>& tallies) {
  CampaignTally total;
  for (const CampaignTally& tally : tallies) {
    total.runs += tally.runs;
    total.done += tally.done;
    total.skipped += tally.skipped;
    total.failed.insert(total.failed.end(), tally.failed.begin(), tally.failed.end());
  }
  return total;
}

std::string describe_tally(const CampaignTally& tally, int ranks) {
  std::string text = std::to_string(tally.runs) + " runs" +
                     (ranks > 1 ? " over " + std::to_string(ranks) + " ranks" : "") + ": " +
                     std::to_string(tally.done) + " done, " + std::to_string(tally.skipped) + " skipped";
  if (!tally.failed.empty())
    text += ", " + std::to_string(tally.failed.size()) + " failed, " + std::to_string(tally.not_started()) +
            " not started";
  return text;
}

nlohmann::json tally_json(const CampaignTally& tally) {
  return {{"runs", tally.runs}, {"done", tally.done}, {"skipped", tally.skipped}, {"failed", tally.failed}};
}

CampaignTally tally_from_json(const nlohmann::json& record) {
  CampaignTally tally;
  record.at("runs").get_to(tally.runs);
  record.at("done").get_to(tally.done);
  record.at("skipped").get_to(tally.skipped);
  record.at("failed").get_to(tally.failed);
  return tally;
}

}  // namespace serene
