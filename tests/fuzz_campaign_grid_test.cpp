// Fuzz corpus of serene_campaign's grid reader: a campaign folder's
// campaign.json and the command's flags, mutated by seeded cases, either run
// (the recorded run is complete, so nothing but the check is done) or are
// refused with one error line and exit code 2, writing nothing. No case
// crashes or hangs.
#include <gtest/gtest.h>

#include "support/folder_snapshot.hpp"
#include "support/fuzz_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::folder_contents;
using serene::testing::InputMutator;
using serene::testing::printable;
using serene::testing::Result;
using serene::testing::shell_quoted;
using serene::testing::slurp;

constexpr int kCases = 40;
// The flags of the campaign every case starts from: one short run.
const std::string kFlags = "--out c --tasks redarm --algos rnd --seeds 1 --budget 20 --threads 1";

class FuzzCampaignGrid : public serene::testing::FuzzBinaryTest {
 protected:
  FuzzCampaignGrid() : FuzzBinaryTest(SERENE_CAMPAIGN_BINARY, "serene_campaign") {}

  void SetUp() override {
    FuzzBinaryTest::SetUp();
    const Result first = run_guarded(kFlags, dir_);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    campaign_json_ = slurp(dir_ / "c" / "campaign.json");
  }

  // Runs the campaign in dir_ with `flags`: a clean result, or one error line
  // with exit code 2 and nothing in dir_ changed.
  void expect_run_or_refused(const std::string& flags) {
    const auto before = folder_contents(dir_);
    const Result result = run_guarded(flags, dir_);
    if (expect_clean_or_one_error_line(result, {2})) {
      EXPECT_TRUE(folder_contents(dir_) == before) << "a refused command changed the folder";
    }
  }

  std::string campaign_json_;
};

TEST_F(FuzzCampaignGrid, MutatedCampaignJsonRunsOrIsRefused) {
  InputMutator mutator(5);
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    std::string kind;
    const std::string record = mutator.any(campaign_json_, kind);
    SCOPED_TRACE("case " + std::to_string(n) + ", " + kind + ": " + printable(record));
    write_file("c/campaign.json", record);
    expect_run_or_refused(kFlags);
  }
}

// The words of `flags`, each quoted for the shell; a NUL byte, which no
// command line can hold, becomes \x01.
std::string quoted_words(std::string flags) {
  std::replace(flags.begin(), flags.end(), '\0', '\x01');
  std::string quoted;
  std::size_t begin = 0;
  for (std::size_t end; (end = flags.find(' ', begin)) != std::string::npos || begin < flags.size();) {
    if (end == std::string::npos) end = flags.size();
    if (end > begin) quoted += shell_quoted(flags.substr(begin, end - begin)) + " ";
    begin = end + 1;
  }
  return quoted;
}

TEST_F(FuzzCampaignGrid, MutatedFlagsRunOrAreRefused) {
  InputMutator mutator(9);
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    std::string kind, flags;
    if (mutator.below(4) == 0) {
      // A command line from a script saved with CRLF line endings.
      kind = "carriage return";
      flags = kFlags;
      const std::size_t space = flags.find(' ', mutator.below(flags.size()));
      flags.insert(space == std::string::npos ? flags.size() : space, "\r");
    } else {
      flags = mutator.any(kFlags, kind);
    }
    SCOPED_TRACE("case " + std::to_string(n) + ", " + kind + ": " + printable(flags));
    write_file("c/campaign.json", campaign_json_);
    expect_run_or_refused(quoted_words(flags));
  }
}

}  // namespace
}  // namespace serene
