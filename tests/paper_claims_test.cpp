// scripts/paper_claims.py on a tiny campaign: runs.csv holds each run's final
// metrics as its summary.json has them, and the claims table's rank test is
// the exact Mann-Whitney test, recomputed here by enumeration. Skipped
// without Debian's python3-scipy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;
using serene::testing::split;

const std::string kPython = "/usr/bin/python3";

// U of xs against ys: pairs with x > y, ties counting one half.
double u_statistic(const std::vector<double>& xs, const std::vector<double>& ys) {
  double u = 0;
  for (double x : xs)
    for (double y : ys) u += x > y ? 1.0 : x == y ? 0.5 : 0.0;
  return u;
}

// The exact two-sided p of Mann-Whitney without ties: twice the share of all
// splits of the pooled values into groups of the same sizes whose U is at least
// the larger of the observed U and its mirror, capped at 1.
double exact_two_sided_p(const std::vector<double>& xs, const std::vector<double>& ys) {
  std::vector<double> pooled = xs;
  pooled.insert(pooled.end(), ys.begin(), ys.end());
  const double observed = std::max(u_statistic(xs, ys), u_statistic(ys, xs));
  std::vector<bool> in_first(pooled.size(), false);
  std::fill(in_first.begin(), in_first.begin() + static_cast<long>(xs.size()), true);
  long splits = 0, as_extreme = 0;
  std::sort(in_first.begin(), in_first.end(), std::greater<>());
  do {
    std::vector<double> a, b;
    for (std::size_t i = 0; i < pooled.size(); ++i) (in_first[i] ? a : b).push_back(pooled[i]);
    ++splits;
    as_extreme += u_statistic(a, b) >= observed;
  } while (std::prev_permutation(in_first.begin(), in_first.end()));
  return std::min(1.0, 2.0 * static_cast<double>(as_extreme) / static_cast<double>(splits));
}

class PaperClaims : public serene::testing::TaskBinaryTest {
 protected:
  PaperClaims() : TaskBinaryTest(kPython, "paper_claims.py") {}
};

TEST_F(PaperClaims, RunsTableAndRankTestFollowTheRuns) {
  if (std::system((kPython + " -c 'import scipy' >/dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "python3-scipy is not installed";
  const fs::path campaign = dir_ / "c";
  const std::string command = std::string(SERENE_CAMPAIGN_BINARY) +
                              " --tasks redarm --algos serene,ns --seeds 1-4 --budget 2000 --out " +
                              campaign.string() + " -- --chunk-size 200 > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;

  const Result claims = run(std::string(SERENE_SCRIPTS_DIR) + "/paper_claims.py " + campaign.string() + " --out " +
                            (dir_ / "out").string());
  ASSERT_EQ(claims.exit_code, 0) << claims.err;

  // runs.csv: one row per run, its final metrics those of its summary.json.
  const std::vector<std::string> lines = split(slurp(dir_ / "out" / "runs.csv"), '\n');
  ASSERT_EQ(lines.size(), 9u);
  const std::vector<std::string> header = split(lines[0], ',');
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::map<std::string, std::vector<double>> coverage;  // per algorithm, in seed order
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> row = split(lines[i], ',');
    ASSERT_LT(at("max_reward_archive_area_2"), row.size());
    const nlohmann::json summary = nlohmann::json::parse(
        slurp(campaign / "redarm" / row[at("algorithm")] / ("seed_" + row[at("seed")]) / "summary.json"));
    EXPECT_EQ(std::stod(row[at("coverage_exploration")]), summary["coverage_exploration"].get<double>());
    EXPECT_EQ(std::stod(row[at("max_reward_archive_area_2")]),
              summary["max_reward_archive_per_area"][2].get<double>());
    EXPECT_EQ(std::stod(row[at("share_exploration")]),
              summary["evals_exploration"].get<double>() / summary["evaluations"].get<double>());
    coverage[row[at("algorithm")]].push_back(summary["coverage_exploration"].get<double>());
  }

  // The coverage claim's p is the exact two-sided test of the 4 + 4 coverages (scipy's
  // choice without ties; with ties it takes the normal approximation).
  std::vector<double> pooled = coverage["serene"];
  pooled.insert(pooled.end(), coverage["ns"].begin(), coverage["ns"].end());
  std::sort(pooled.begin(), pooled.end());
  ASSERT_EQ(std::adjacent_find(pooled.begin(), pooled.end()), pooled.end()) << "these seeds tie";
  const std::string table = slurp(dir_ / "out" / "claims.md");
  const std::string claim = "| SERENE explores about as well as NS | redarm | final coverage |";
  const auto row_at = table.find(claim);
  ASSERT_NE(row_at, std::string::npos) << table;
  const std::string row = table.substr(row_at, table.find('\n', row_at) - row_at);
  const auto p_at = row.find("two-sided p = ");
  ASSERT_NE(p_at, std::string::npos) << row;
  const double p = std::stod(row.substr(p_at + 14));
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.3g", exact_two_sided_p(coverage["serene"], coverage["ns"]));
  EXPECT_EQ(row.substr(p_at + 14, std::string(expected).size()), expected) << row;
  EXPECT_NE(row.find(p >= 0.05 ? "holds (no difference detected)" : "does not hold"), std::string::npos) << row;
}

}  // namespace
}  // namespace serene
