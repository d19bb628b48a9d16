// scripts/paper_claims.py on a tiny campaign: runs.csv holds each run's final
// metrics as its summary.json has them, and the claims table's rank test is
// the exact Mann-Whitney test, recomputed here by enumeration. On hand-made
// run folders where the paper's text and the released analysis read the files
// differently: each reading's values, pace's never-reaches-ranks-last rule,
// the spread test and the "Beyond the paper" table. And the rebuild from run
// records (scripts/run_records.py): byte for byte, and restored runs that
// serene_campaign skips. Skipped without Debian's python3-scipy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::occurrences;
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
// The share of all splits of the pooled values into groups of the sizes of xs
// and ys whose U of the first against the second is `at_least` the observed U
// (or at most it).
double exact_tail(const std::vector<double>& xs, const std::vector<double>& ys, bool at_least) {
  std::vector<double> pooled = xs;
  pooled.insert(pooled.end(), ys.begin(), ys.end());
  const double observed = u_statistic(xs, ys);
  std::vector<bool> in_first(pooled.size(), false);
  std::fill(in_first.begin(), in_first.begin() + static_cast<long>(xs.size()), true);
  long splits = 0, as_extreme = 0;
  std::sort(in_first.begin(), in_first.end(), std::greater<>());
  do {
    std::vector<double> a, b;
    for (std::size_t i = 0; i < pooled.size(); ++i) (in_first[i] ? a : b).push_back(pooled[i]);
    ++splits;
    const double u = u_statistic(a, b);
    as_extreme += at_least ? u >= observed : u <= observed;
  } while (std::prev_permutation(in_first.begin(), in_first.end()));
  return static_cast<double>(as_extreme) / static_cast<double>(splits);
}

// The exact one-sided p of Mann-Whitney without ties, alternative "xs less than ys".
double exact_less_p(const std::vector<double>& xs, const std::vector<double>& ys) { return exact_tail(xs, ys, false); }

double exact_two_sided_p(const std::vector<double>& xs, const std::vector<double>& ys) {
  const bool upper = u_statistic(xs, ys) >= u_statistic(ys, xs);
  return std::min(1.0, 2.0 * exact_tail(xs, ys, upper));
}

// A p as the tables print it.
std::string printed(double p) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", p);
  return text;
}

// The row of a Markdown table that starts with `start`; empty if none.
std::string row_starting(const std::string& table, const std::string& start) {
  const auto at = table.find("\n" + start);
  return at == std::string::npos ? "" : table.substr(at + 1, table.find('\n', at + 1) - at - 1);
}

const double kNever = std::numeric_limits<double>::infinity();

// A hand-made Curling run of 200 000 evaluations: the fields of config.json and
// summary.json the scripts read, metrics.csv every 10 000 evaluations, and one
// archive of (area, evaluation index, reward) rows.
struct HandRun {
  std::string algorithm;
  int seed;
  double coverage;
  long unrewarded;      // evaluations no area rewarded (the rest rewarded in area 0)
  long exploration = 0; // SERENE: its NS phase (the rest are emitter evaluations in area 0)
  // Per area: (evaluations from which the returned archives hold the reward, reward).
  std::vector<std::vector<std::pair<long, double>>> archive_reward{{}, {}};
  std::vector<std::tuple<int, long, double>> final_archive{};  // (area, evaluation index, reward)
};

constexpr long kBudget = 200000;

double reward_after(const std::vector<std::pair<long, double>>& steps, long evaluations) {
  double reward = 0;
  for (const auto& [from, value] : steps)
    if (from <= evaluations) reward = value;
  return reward;
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

void write_campaign(const fs::path& folder, const std::vector<std::string>& algorithms, int seeds) {
  nlohmann::json grid = {{"tasks", {"curling"}},           {"algorithms", algorithms},
                         {"budgets", {{"curling", kBudget}}}, {"run_arguments", nlohmann::json::array()},
                         {"seeds", nlohmann::json::array()}};
  for (int seed = 1; seed <= seeds; ++seed) grid["seeds"].push_back(seed);
  write_file(folder / "campaign.json", grid.dump(2));
}

void write_run(const fs::path& campaign, const HandRun& run) {
  const fs::path folder = campaign / "curling" / run.algorithm / ("seed_" + std::to_string(run.seed));
  write_file(folder / "config.json", nlohmann::json{{"task", "curling"},
                                                    {"algorithm", run.algorithm},
                                                    {"seed", run.seed},
                                                    {"budget", kBudget},
                                                    {"problem", {{"reward_areas", 2}}}}
                                         .dump(2));
  std::string metrics = "evaluations,max_reward_archive_area_0,max_reward_archive_area_1\n";
  for (long evaluations = 10000; evaluations <= kBudget; evaluations += 10000)
    metrics += std::to_string(evaluations) + "," + std::to_string(reward_after(run.archive_reward[0], evaluations)) +
               "," + std::to_string(reward_after(run.archive_reward[1], evaluations)) + "\n";
  write_file(folder / "metrics.csv", metrics);
  std::string archive = "bd_x,bd_y,reward,area,evaluation\n0.5,0.5,0,-1,7\n";
  for (const auto& [area, evaluation, reward] : run.final_archive)
    archive += "0.5,0.5," + std::to_string(reward) + "," + std::to_string(area) + "," + std::to_string(evaluation) + "\n";
  write_file(folder / "elite_archive.csv", archive);
  const std::vector<double> final_reward = {reward_after(run.archive_reward[0], kBudget),
                                            reward_after(run.archive_reward[1], kBudget)};
  nlohmann::json summary = {{"task", "curling"},
                            {"algorithm", run.algorithm},
                            {"seed", run.seed},
                            {"evaluations", kBudget},
                            {"coverage", run.coverage},
                            {"coverage_exploration", run.coverage},
                            {"uniformity", 0.5},
                            {"archives", {{"elite_archive", {{"coverage", run.coverage}, {"size", 10}}}}},
                            {"max_reward_per_area", final_reward},
                            {"max_reward_archive_per_area", final_reward},
                            {"evals_exploration", run.unrewarded},
                            {"evals_per_area", {kBudget - run.unrewarded, 0}},
                            {"wall_seconds", 1.0},
                            {"evaluation_seconds", 1.0},
                            {"evaluations_per_second", 1.0}};
  if (run.algorithm == "serene") {
    summary["evals_per_phase"] = {{"exploration", run.exploration}, {"bootstrap", 0},
                                  {"emitter", kBudget - run.exploration}};
    summary["algorithm_summary"] = {{"emitter_evaluations_area_0", kBudget - run.exploration},
                                    {"emitter_evaluations_area_1", 0}};
  }
  write_file(folder / "summary.json", summary.dump(2));
}

class PaperClaims : public serene::testing::TaskBinaryTest {
 protected:
  PaperClaims() : TaskBinaryTest(kPython, "paper_claims.py") {}

  static bool have_scipy() { return std::system((kPython + " -c 'import scipy' >/dev/null 2>&1").c_str()) == 0; }

  // paper_claims.py's claims.md of the campaign folder `campaign`.
  std::string claims_of(const fs::path& campaign) {
    const Result claims = run(std::string(SERENE_SCRIPTS_DIR) + "/paper_claims.py " + campaign.string() + " --out " +
                              (dir_ / "out").string());
    EXPECT_EQ(claims.exit_code, 0) << claims.err;
    return slurp(dir_ / "out" / "claims.md");
  }

  // A hand-made grid of SERENE, ME and CMA-ME, seeds 1-4, whose numbers the
  // tests below work out by hand. Seed s (0-based i = s - 1):
  // - budget: SERENE leaves 0.950 + 0.002 i of its evaluations unrewarded, and
  //   spends 0.50 + 0.02 i in its NS phase; ME leaves 0.90 - 0.02 i unrewarded.
  // - area 0: SERENE holds 0.5 from the start. ME's grid holds 0.5 from 10 000,
  //   0.99 from 100 000, and 0.995 from 150 000, which replaced the 0.99 elite:
  //   its final archive holds 0.5 (evaluated at index 5 000), 0.7 (100 000) and
  //   0.995 (149 999).
  // - area 1: SERENE reaches 0.95 after 10 000, 30 000, 50 000, 70 000
  //   evaluations, ME after 20 000, 40 000, 60 000 and never.
  // - coverage: SERENE 0.20 + 0.01 i, ME 0.60 + 0.01 i, CMA-ME 0.1, 0.3, 0.6, 0.9.
  fs::path hand_made_grid() {
    const fs::path grid = dir_ / "grid";
    write_campaign(grid, {"serene", "me", "cmame"}, 4);
    const long serene_reach[] = {10000, 30000, 50000, 70000};
    const long me_reach[] = {20000, 40000, 60000, 0};
    const double cmame_coverage[] = {0.1, 0.3, 0.6, 0.9};
    for (int i = 0; i < 4; ++i) {
      HandRun serene{"serene", i + 1, 0.20 + 0.01 * i, 190000 + 400 * i, 100000 + 4000 * i};
      serene.archive_reward = {{{0, 0.5}}, {{serene_reach[i], 0.95}}};
      serene.final_archive = {{0, 0, 0.5}, {1, serene_reach[i] - 1, 0.95}};
      write_run(grid, serene);
      HandRun me{"me", i + 1, 0.60 + 0.01 * i, 180000 - 4000 * i};
      me.archive_reward = {{{10000, 0.5}, {100000, 0.99}, {150000, 0.995}}, {}};
      // 0.7 at index 100 000, the first evaluation after 10^5, then replaced too.
      me.final_archive = {{0, 5000, 0.5}, {0, 100000, 0.7}, {0, 149999, 0.995}};
      if (me_reach[i] > 0) {
        me.archive_reward[1] = {{me_reach[i], 0.95}};
        me.final_archive.emplace_back(1, me_reach[i] - 1, 0.95);
      }
      write_run(grid, me);
      write_run(grid, HandRun{"cmame", i + 1, cmame_coverage[i], kBudget});
    }
    return grid;
  }
};

TEST_F(PaperClaims, RunsTableAndRankTestFollowTheRuns) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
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
  const std::string expected = printed(exact_two_sided_p(coverage["serene"], coverage["ns"]));
  EXPECT_EQ(row.substr(p_at + 14, expected.size()), expected) << row;
  EXPECT_NE(row.find(p >= 0.05 ? "holds (no difference detected)" : "does not hold"), std::string::npos) << row;
}

TEST_F(PaperClaims, BudgetSplitInBothReadings) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const std::string claims = claims_of(hand_made_grid());
  const std::string claim = "| SERENE splits exploration and exploitation more evenly than the baselines | curling | ";
  // By reward SERENE is 0.45 to 0.456 from an even split, ME 0.34 to 0.40: every
  // SERENE run is less even, p of the opposite 1/70.
  EXPECT_EQ(row_starting(claims, claim + "paper's text: unrewarded share"),
            claim + "paper's text: unrewarded share (tested: its distance from 0.5) | serene 0.953 ± 0.003; "
                    "me 0.870 ± 0.026 | one-sided p = 1 | opposite |");
  // By phase SERENE is 0 to 0.06 from it: every SERENE run is more even, p = 1/70.
  EXPECT_EQ(row_starting(claims, claim + "released analysis: unrewarded share"),
            claim + "released analysis: unrewarded share (tested: its distance from 0.5) | serene 0.530 ± 0.026; "
                    "me 0.870 ± 0.026 | one-sided p = " + printed(1.0 / 70) + " | holds |");
}

TEST_F(PaperClaims, RewardAtTenToTheFiveInBothReadings) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const fs::path grid = hand_made_grid();
  const std::string claims = claims_of(grid);
  const std::string claim = "| ME improves reward more slowly than SERENE | curling | ";
  // ME's grid held 0.99 at 100 000; its final archive holds only the 0.5 from before.
  const std::string paper = row_starting(claims, claim + "paper's text: max reward area 0 at 100000 evaluations | "
                                                         "serene 0.500 ± 0.000; me 0.990 ± 0.000 | one-sided p = ");
  ASSERT_NE(paper, "") << claims;
  EXPECT_EQ(paper.substr(paper.size() - 12), "| opposite |") << paper;
  EXPECT_EQ(row_starting(claims, claim + "released analysis: max reward area 0 at 100000"),
            claim + "released analysis: max reward area 0 at 100000 evaluations | serene 0.500 ± 0.000; "
                    "me 0.500 ± 0.000 | all values equal | does not hold (equal) |");
  // runs.csv has both, and the released pace: 0.995 was evaluated at index 149 999.
  const std::vector<std::string> lines = split(slurp(dir_ / "out" / "runs.csv"), '\n');
  const std::vector<std::string> header = split(lines[0], ',');
  const auto cell = [&](const std::vector<std::string>& row, const std::string& name) {
    const auto found = std::find(header.begin(), header.end(), name);
    EXPECT_NE(found, header.end()) << name;
    return row.at(static_cast<std::size_t>(found - header.begin()));
  };
  int me_rows = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> row = split(lines[i], ',');
    if (cell(row, "algorithm") != "me") continue;
    ++me_rows;
    EXPECT_EQ(std::stod(cell(row, "max_reward_archive_area_0_at_100000")), 0.99);
    EXPECT_EQ(std::stod(cell(row, "released_max_reward_area_0_at_100000")), 0.5);
    EXPECT_EQ(cell(row, "evaluations_to_0.9_area_0"), "100000");
    EXPECT_EQ(cell(row, "released_evaluations_to_0.9_area_0"), "150000");
  }
  EXPECT_EQ(me_rows, 4);
}

TEST_F(PaperClaims, PaceRanksARunThatNeverGetsThereLast) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const std::string claims = claims_of(hand_made_grid());
  const std::vector<double> serene = {10000, 30000, 50000, 70000};
  const std::vector<double> me = {20000, 40000, 60000, kNever};
  // The rule matters here: without ME's fourth run, or with it first, p differs.
  const double p = exact_less_p(serene, me);
  ASSERT_NE(printed(p), printed(exact_less_p(serene, {20000, 40000, 60000})));
  ASSERT_NE(printed(p), printed(exact_less_p(serene, {0, 20000, 40000, 60000})));
  for (const std::string reading : {"paper's text", "released analysis"}) {
    const std::string start = "| ME improves reward more slowly than SERENE | curling | " + reading +
                              ": evaluations to reach 0.9 in area 1 (pace; never ranks last) | ";
    EXPECT_EQ(row_starting(claims, start),
              start + "serene 40000 ± 25820; me 40000 ± 20000 (3 of 4) | one-sided p = " + printed(p) +
                  " | not significant |");
  }
}

TEST_F(PaperClaims, SpreadIsTestedOnDeviationsFromTheMedian) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const std::string claims = claims_of(hand_made_grid());
  // CMA-ME's coverages lie 0.15 to 0.45 from their median, ME's 0.005 to 0.015:
  // every CMA-ME deviation is larger. (Its coverages themselves are not larger
  // than ME's, so a test of the values would not hold.) ME's deviations tie in
  // two pairs, so scipy takes the normal approximation: U = 16 of 16, mean 8,
  // variance 16/12 (9 - 12/56), continuity 0.5, z = 2.19, p = 0.0142.
  const std::string start = "| CMA-ME is more variable | curling | final coverage (tested: absolute deviation from "
                            "the median) | cmame 0.475 ± 0.350; me 0.615 ± 0.013 | ";
  EXPECT_EQ(row_starting(claims, start), start + "one-sided p = 0.0142 | holds |");
}

TEST_F(PaperClaims, BeyondThePaperSetsANestedCampaignAgainstTheGrid) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const fs::path grid = hand_made_grid();
  write_campaign(grid / "nested", {"serene"}, 4);
  std::vector<double> grid_coverage, nested_coverage;
  for (int i = 0; i < 4; ++i) {
    HandRun serene{"serene", i + 1, 0.70 + 0.01 * i, 190000, 100000};
    serene.archive_reward = {{{0, 0.5}}, {}};
    serene.final_archive = {{0, 0, 0.5}};
    write_run(grid / "nested", serene);
    grid_coverage.push_back(0.20 + 0.01 * i);
    nested_coverage.push_back(0.70 + 0.01 * i);
  }
  const std::string claims = claims_of(grid);
  const std::string start = "| grid/nested | curling | serene | 4 vs 4 | final coverage | ";
  EXPECT_EQ(row_starting(claims.substr(claims.find("## Beyond the paper")), start),
            start + "0.215 ± 0.013 | 0.715 ± 0.013 | p = " + printed(exact_two_sided_p(grid_coverage, nested_coverage)) +
                " |");
  EXPECT_EQ(occurrences(slurp(dir_ / "out" / "runs.csv"), "\ngrid/nested,curling,serene,"), 4u);
}

TEST_F(PaperClaims, RebuildFromRunRecordsIsByteForByte) {
  if (!have_scipy()) GTEST_SKIP() << "python3-scipy is not installed";
  const std::string campaign_binary = SERENE_CAMPAIGN_BINARY;
  const std::string scripts = SERENE_SCRIPTS_DIR;
  const auto campaign = [&](const fs::path& out, const std::string& algorithms, const std::string& flags) {
    return campaign_binary + " --tasks redarm --algos " + algorithms + " --seeds 1-2 --budget 2000 --out " +
           out.string() + " -- --chunk-size 200 " + flags;
  };
  const fs::path grid = dir_ / "runs" / "grid", variants = dir_ / "runs" / "variants";
  for (const std::string& command :
       {campaign(grid, "serene,cmame", ""), campaign(grid / "distance", "serene", "--emitter-sigma-scale distance"),
        campaign(variants / "default", "serene", ""),
        campaign(variants / "released", "serene", "--bootstrap-rule released")})
    ASSERT_EQ(run_command(command).exit_code, 0) << command;
  const auto tables = [&](const std::string& arguments) {
    const fs::path out = dir_ / "tables";
    fs::remove_all(out);
    const Result made = run(scripts + "/paper_claims.py " + arguments + " --out " + out.string());
    EXPECT_EQ(made.exit_code, 0) << made.err;
    return slurp(out / "runs.csv") + slurp(out / "claims.md") + slurp(out / "variants.md");
  };
  const std::string from_runs = tables(grid.string() + " --variants " + variants.string());
  ASSERT_NE(from_runs.find("| grid/distance (`--chunk-size 200 --emitter-sigma-scale distance`) | redarm |"),
            std::string::npos);

  const fs::path results = dir_ / "results";
  const Result collected = run(scripts + "/run_records.py collect " + grid.string() + " --variants " +
                               variants.string() + " --into " + results.string());
  ASSERT_EQ(collected.exit_code, 0) << collected.err;
  EXPECT_FALSE(fs::exists(results / "inputs" / "grid" / "redarm" / "serene" / "seed_1" / "novelty_archive.csv"));
  EXPECT_EQ(tables("--from " + results.string()), from_runs);

  // Restored, the runs are complete to serene_campaign and give the same tables.
  const fs::path back = dir_ / "back";
  const Result restored = run(scripts + "/run_records.py restore " + results.string() + " --into " + back.string());
  ASSERT_EQ(restored.exit_code, 0) << restored.err;
  EXPECT_NE(restored.out.find("10 runs restored"), std::string::npos) << restored.out;
  const Result resumed = run_command(campaign(back / "grid", "serene,cmame", ""));
  EXPECT_NE(resumed.out.find("(4 runs: 0 done, 4 skipped)"), std::string::npos) << resumed.out;
  EXPECT_EQ(tables((back / "grid").string() + " --variants " + (back / "variants").string()), from_runs);

  // A collect that would drop a recorded run is refused, and the records stay.
  fs::remove(grid / "redarm" / "cmame" / "seed_2" / "summary.json");
  const Result dropping = run(scripts + "/run_records.py collect " + grid.string() + " --variants " +
                              variants.string() + " --into " + results.string());
  EXPECT_EQ(dropping.exit_code, 1);
  EXPECT_NE(dropping.err.find("would drop 1 run records"), std::string::npos) << dropping.err;
  EXPECT_EQ(tables("--from " + results.string()), from_runs);
}

TEST_F(PaperClaims, FromAFolderWithoutRecordsIsOneErrorLine) {
  const Result result = run(std::string(SERENE_SCRIPTS_DIR) + "/paper_claims.py --from " + dir_.string() +
                            " --out " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(occurrences(result.err, "\n"), 1u) << result.err;
  EXPECT_NE(result.err.find("holds no run records"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace serene
