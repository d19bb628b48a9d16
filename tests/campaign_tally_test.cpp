// The tally of a campaign: the ranks' counts summed for rank 0's closing
// line, failed runs named in rank order, and the runs never started.
#include <gtest/gtest.h>

#include "apps/campaign/campaign_tally.hpp"

namespace serene {
namespace {

CampaignTally tally(std::size_t runs, std::size_t done, std::size_t skipped, std::vector<std::string> failed) {
  CampaignTally result;
  result.runs = runs;
  result.done = done;
  result.skipped = skipped;
  result.failed = std::move(failed);
  return result;
}

TEST(CampaignTally, RanksAreSummedWithTheirFailuresInRankOrder) {
  const CampaignTally total = sum_tallies({tally(5, 1, 1, {"redarm ns seed 1"}), tally(4, 3, 1, {}),
                                           tally(4, 0, 0, {"hardmaze ns seed 3", "hardmaze ns seed 6"})});
  EXPECT_EQ(total.runs, 13u);
  EXPECT_EQ(total.done, 4u);
  EXPECT_EQ(total.skipped, 2u);
  EXPECT_EQ(total.failed, (std::vector<std::string>{"redarm ns seed 1", "hardmaze ns seed 3", "hardmaze ns seed 6"}));
  EXPECT_EQ(total.not_started(), 4u);
  EXPECT_EQ(describe_tally(total, 3), "13 runs over 3 ranks: 4 done, 2 skipped, 3 failed, 4 not started");
}

TEST(CampaignTally, DescriptionNamesRanksAndFailuresOnlyWhenThereAreAny) {
  EXPECT_EQ(describe_tally(tally(12, 10, 2, {}), 1), "12 runs: 10 done, 2 skipped");
  EXPECT_EQ(describe_tally(tally(12, 0, 12, {}), 4), "12 runs over 4 ranks: 0 done, 12 skipped");
}

TEST(CampaignTally, SurvivesTheTripToRankZero) {
  const CampaignTally sent = tally(7, 2, 3, {"curling me seed 2"});
  const CampaignTally received = tally_from_json(nlohmann::json::parse(tally_json(sent).dump()));
  EXPECT_EQ(received.runs, 7u);
  EXPECT_EQ(received.done, 2u);
  EXPECT_EQ(received.skipped, 3u);
  EXPECT_EQ(received.failed, sent.failed);
}

}  // namespace
}  // namespace serene
