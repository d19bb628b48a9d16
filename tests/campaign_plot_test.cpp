// scripts/plot_campaign.py on a tiny campaign: the four figures (PNG and PDF)
// and the summary table, whose numbers are the mean ± std of the runs'
// summary.json. Skipped without Debian's python3-matplotlib.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;

const std::string kPython = "/usr/bin/python3";

class CampaignPlot : public serene::testing::TaskBinaryTest {
 protected:
  CampaignPlot() : TaskBinaryTest(kPython, "plot_campaign.py") {}
};

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, separator);) cells.push_back(cell);
  return cells;
}

TEST_F(CampaignPlot, TinyCampaignGetsItsFiguresAndSummary) {
  if (std::system((kPython + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path campaign = dir_ / "c";
  const std::string command = std::string(SERENE_CAMPAIGN_BINARY) +
                              " --tasks redarm --algos serene,ns --seeds 1-2 --budget 2000 --out " + campaign.string() +
                              " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);

  const Result plotted = run(std::string(SERENE_SCRIPTS_DIR) + "/plot_campaign.py " + campaign.string());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.err;
  for (const char* figure : {"coverage", "max_reward", "budget_split", "archives"}) {
    const fs::path png = campaign / "figures" / (std::string(figure) + ".png");
    const fs::path pdf = campaign / "figures" / (std::string(figure) + ".pdf");
    EXPECT_EQ(slurp(png).substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
    EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-") << pdf;
    EXPECT_NE(plotted.out.find(png.string() + "\n"), std::string::npos) << "path printed: " << png;
  }
  EXPECT_NE(plotted.out.find((campaign / "summary.md").string()), std::string::npos);

  // summary.csv: one row per (task, algorithm), mean and sample std over the seeds.
  const std::vector<std::string> lines = split(slurp(campaign / "summary.csv"), '\n');
  ASSERT_EQ(lines.size(), 3u);
  const std::vector<std::string> header = split(lines[0], ',');
  EXPECT_EQ(header[3], "coverage_mean");
  EXPECT_EQ(header[9], "max_reward_area_1_mean");
  for (const std::string& line : {lines[1], lines[2]}) {
    const std::vector<std::string> row = split(line, ',');
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[0], "redarm");
    EXPECT_EQ(row[2], "2");
    double coverage[2], reward[2];
    for (int seed = 1; seed <= 2; ++seed) {
      const auto summary =
          nlohmann::json::parse(slurp(campaign / "redarm" / row[1] / ("seed_" + std::to_string(seed)) / "summary.json"));
      coverage[seed - 1] = summary["coverage"];
      reward[seed - 1] = summary["max_reward_per_area"][1];
    }
    EXPECT_NEAR(std::stod(row[3]), (coverage[0] + coverage[1]) / 2, 1e-12) << row[1];
    EXPECT_NEAR(std::stod(row[4]), std::abs(coverage[0] - coverage[1]) / std::sqrt(2.0), 1e-12) << row[1];
    EXPECT_NEAR(std::stod(row[10]), std::abs(reward[0] - reward[1]) / std::sqrt(2.0), 1e-12) << row[1];
  }
  const std::string markdown = slurp(campaign / "summary.md");
  EXPECT_NE(markdown.find("| redarm | ns | 2 | "), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| redarm | serene | 2 | "), std::string::npos) << markdown;
}

}  // namespace
}  // namespace serene
