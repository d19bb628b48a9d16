// scripts/plot_campaign.py on a tiny campaign: the five figures (PNG and PDF)
// and the summary table, whose numbers are the mean ± std of the runs'
// summary.json. Skipped without Debian's python3-matplotlib.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;
using serene::testing::split;

const std::string kPython = "/usr/bin/python3";

class CampaignPlot : public serene::testing::TaskBinaryTest {
 protected:
  CampaignPlot() : TaskBinaryTest(kPython, "plot_campaign.py") {}

  // A campaign of the arm, run into dir_/c.
  fs::path run_campaign(const std::string& algorithms, const std::string& seeds, long budget) {
    const fs::path campaign = dir_ / "c";
    const std::string command = std::string(SERENE_CAMPAIGN_BINARY) + " --tasks redarm --algos " + algorithms +
                                " --seeds " + seeds + " --budget " + std::to_string(budget) + " --out " +
                                campaign.string() + " > /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return campaign;
  }
};

TEST_F(CampaignPlot, TinyCampaignGetsItsFiguresAndSummary) {
  if (std::system((kPython + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path campaign = run_campaign("serene,ns", "1-2", 2000);

  const Result plotted = run(std::string(SERENE_SCRIPTS_DIR) + "/plot_campaign.py " + campaign.string());
  ASSERT_EQ(plotted.exit_code, 0) << plotted.err;
  for (const char* figure : {"coverage", "max_reward", "max_reward_released", "budget_split", "archives"}) {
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
  const auto column = [&](const std::string& name) {
    const auto found = std::find(header.begin(), header.end(), name);
    EXPECT_NE(found, header.end()) << name;
    return static_cast<std::size_t>(found - header.begin());
  };
  // Each summary.csv column and the summary.json value it averages.
  const std::vector<std::pair<std::string, nlohmann::json::json_pointer>> columns = {
      {"coverage", nlohmann::json::json_pointer("/coverage")},
      {"coverage_exploration", nlohmann::json::json_pointer("/coverage_exploration")},
      {"max_reward_area_1", nlohmann::json::json_pointer("/max_reward_per_area/1")},
      {"max_reward_archive_area_1", nlohmann::json::json_pointer("/max_reward_archive_per_area/1")}};
  for (const std::string& line : {lines[1], lines[2]}) {
    const std::vector<std::string> row = split(line, ',');
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[0], "redarm");
    EXPECT_EQ(row[2], "2");
    for (const auto& [name, pointer] : columns) {
      double value[2];
      for (int seed = 1; seed <= 2; ++seed)
        value[seed - 1] = nlohmann::json::parse(
            slurp(campaign / "redarm" / row[1] / ("seed_" + std::to_string(seed)) / "summary.json"))[pointer];
      EXPECT_NEAR(std::stod(row[column(name + "_mean")]), (value[0] + value[1]) / 2, 1e-12) << row[1] << name;
      EXPECT_NEAR(std::stod(row[column(name + "_std")]), std::abs(value[0] - value[1]) / std::sqrt(2.0), 1e-12)
          << row[1] << name;
    }
  }
  const std::string markdown = slurp(campaign / "summary.md");
  EXPECT_NE(markdown.find("| redarm | ns | 2 | "), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| redarm | serene | 2 | "), std::string::npos) << markdown;
}

TEST_F(CampaignPlot, MetricFlagChoosesWhichReadingIsPlotted) {
  if (std::system((kPython + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed";
  const fs::path campaign = run_campaign("serene,ns", "1", 3000);
  // The readings differ: SERENE's emitters reach cells its exploration did
  // not, and NS evaluates rewarded policies it does not archive.
  const auto summary = [&](const std::string& algorithm) {
    return nlohmann::json::parse(slurp(campaign / "redarm" / algorithm / "seed_1" / "summary.json"));
  };
  ASSERT_LT(summary("serene")["coverage_exploration"].get<double>(), summary("serene")["coverage"].get<double>());
  ASSERT_NE(summary("ns")["max_reward_archive_per_area"], summary("ns")["max_reward_per_area"]);

  const std::string script = std::string(SERENE_SCRIPTS_DIR) + "/plot_campaign.py ";
  // The coverage and max reward figures (PNG bytes) plotted with `flags`.
  const auto plot = [&](const std::string& flags) {
    EXPECT_EQ(run(script + flags + campaign.string()).exit_code, 0) << flags;
    return std::make_pair(slurp(campaign / "figures" / "coverage.png"),
                          slurp(campaign / "figures" / "max_reward.png"));
  };
  const auto by_default = plot("");
  const auto all_evaluations = plot("--metric all-evaluations ");
  EXPECT_EQ(plot("--metric paper "), by_default);  // the default is the paper's reading
  EXPECT_NE(all_evaluations.first, by_default.first);
  EXPECT_NE(all_evaluations.second, by_default.second);
  EXPECT_NE(run(script + "--metric best " + campaign.string()).exit_code, 0);
}

}  // namespace
}  // namespace serene
