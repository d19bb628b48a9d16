// The three baselines NSGA-II, ME and CMA-ME through the task binaries: the
// same flags as every algorithm, their own flags in --help and config.json,
// their archives in the common CSV shape, one-line errors on bad values.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "support/task_binary_test.hpp"

namespace serene {
namespace {

using serene::testing::csv_header;
using serene::testing::Result;
using serene::testing::slurp;

class RedarmBaselines : public serene::testing::TaskBinaryTest {
 protected:
  RedarmBaselines() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}
};

class HardmazeBaselines : public serene::testing::TaskBinaryTest {
 protected:
  HardmazeBaselines() : TaskBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}
};

TEST_F(RedarmBaselines, HelpNamesTheAlgorithmsAndTheirFlags) {
  const Result result = run("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("ns|rnd|serene|nsga2|me|cmame"), std::string::npos) << result.out;
  for (const char* flag : {"--me-initial", "--me-batch", "--cmame-emitters", "--cmame-population", "--cmame-sigma0",
                           "--cmame-ranking"})
    EXPECT_NE(result.out.find(flag), std::string::npos) << flag;
}

TEST_F(RedarmBaselines, EachRunsWithTheSharedFlagsAndWritesItsArchive) {
  const std::map<std::string, std::string> archive_of = {
      {"nsga2", "novelty_archive"}, {"me", "elite_archive"}, {"cmame", "elite_archive"}};
  for (const auto& [algo, archive] : archive_of) {
    SCOPED_TRACE(algo);
    const auto out = dir_ / algo;
    const Result result = run("--algo " + algo + " --budget 1500 --seed 2 --threads 2 --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["evaluations"], 1500);
    EXPECT_EQ(summary["algorithm"], algo);
    EXPECT_GT(summary["archives"][archive]["size"].get<long>(), 0);
    EXPECT_NE(csv_header(slurp(out / (archive + ".csv"))).find(",g227,bd_x,bd_y,reward,area,evaluation"),
              std::string::npos);
    const auto config = nlohmann::json::parse(slurp(out / "config.json"));
    EXPECT_EQ(config["algorithm"], algo);
    const auto& settings = config["algorithm_settings"];
    EXPECT_EQ(settings.contains("map_elites"), algo != "nsga2");
    EXPECT_EQ(settings.contains("cma_me"), algo == "cmame");
  }
}

TEST_F(RedarmBaselines, ConfigHoldsTheirSettings) {
  const auto me = dir_ / "me";
  ASSERT_EQ(run("--algo me --budget 300 --me-initial 50 --me-batch 25 --out " + me.string()).exit_code, 0);
  auto config = nlohmann::json::parse(slurp(me / "config.json"));
  EXPECT_EQ(config["algorithm_settings"]["map_elites"],
            nlohmann::json({{"grid_cells_per_axis", 50}, {"initial", 50}, {"batch", 25}}));
  const auto cmame = dir_ / "cmame";
  ASSERT_EQ(run("--algo cmame --budget 300 --cmame-emitters 3 --cmame-population 10 --cmame-sigma0 0.25 "
                "--cmame-ranking entered-first --out " +
                cmame.string())
                .exit_code,
            0);
  config = nlohmann::json::parse(slurp(cmame / "config.json"));
  EXPECT_EQ(config["algorithm_settings"]["cma_me"],
            nlohmann::json({{"emitters", 3}, {"population", 10}, {"sigma0", 0.25}, {"ranking", "entered-first"}}));
  EXPECT_EQ(config["algorithm_settings"]["map_elites"],
            nlohmann::json({{"grid_cells_per_axis", 50}, {"initial", 100}}));
  const auto summary = nlohmann::json::parse(slurp(cmame / "summary.json"));
  EXPECT_EQ(summary["algorithm_summary"]["generations"], 6);  // (300 - 100) / 30, whole
}

TEST_F(RedarmBaselines, GridSettingsShapeTheArchiveAndTheirRecord) {
  const auto regular = dir_ / "regular";
  ASSERT_EQ(run("--algo me --cells 4 --budget 600 --seed 3 --out " + regular.string()).exit_code, 0);
  auto config = nlohmann::json::parse(slurp(regular / "config.json"));
  EXPECT_EQ(config["algorithm_settings"]["map_elites"],
            nlohmann::json({{"cells", 4}, {"grid_cells_per_axis", 4}, {"initial", 100}, {"batch", 100}}));
  auto summary = nlohmann::json::parse(slurp(regular / "summary.json"));
  EXPECT_LE(summary["algorithm_summary"]["elites"].get<double>(), 16);
  EXPECT_GT(summary["algorithm_summary"]["elites"].get<double>(), 1);
  for (const std::string algo : {"me", "cmame"}) {
    const auto out = dir_ / ("cvt_" + algo);
    ASSERT_EQ(run("--algo " + algo + " --grid cvt --centroids 30 --budget 600 --seed 3 --out " + out.string()).exit_code,
              0);
    config = nlohmann::json::parse(slurp(out / "config.json"));
    EXPECT_EQ(config["algorithm_settings"]["map_elites"]["grid"], "cvt") << algo;
    EXPECT_EQ(config["algorithm_settings"]["map_elites"]["centroids"], 30) << algo;
    EXPECT_FALSE(config["algorithm_settings"]["map_elites"].contains("grid_cells_per_axis")) << algo;
    summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_LE(summary["algorithm_summary"]["elites"].get<double>(), 30) << algo;
    EXPECT_GT(summary["algorithm_summary"]["elites"].get<double>(), 1) << algo;
  }
}

TEST_F(RedarmBaselines, GridSettingsThatCannotHoldAreOneLineErrors) {
  const std::string out = " --out " + (dir_ / "run").string();
  expect_error("--algo me --cells 5000 --budget 10" + out, "--cells 5000");
  expect_error("--algo cmame --grid cvt --cells 10 --budget 10" + out, "--cells");
  expect_error("--algo me --centroids 10 --budget 10" + out, "--centroids");
  expect_error("--algo me --grid hexagons --budget 10" + out, "--grid");
  expect_error("--algo me --grid cvt --centroids 0 --budget 10" + out, "--centroids");
  expect_error("--algo me --grid cvt --centroids 20001 --budget 10" + out, "--centroids");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

TEST_F(RedarmBaselines, OneAndTwoThreadsGiveTheSameFiles) {
  for (const std::string algo : {"nsga2", "me", "cmame"}) {
    const auto one = dir_ / (algo + "1"), two = dir_ / (algo + "2");
    ASSERT_EQ(run("--algo " + algo + " --budget 1300 --seed 5 --threads 1 --out " + one.string()).exit_code, 0);
    ASSERT_EQ(run("--algo " + algo + " --budget 1300 --seed 5 --threads 2 --out " + two.string()).exit_code, 0);
    const std::string archive = algo == "nsga2" ? "novelty_archive.csv" : "elite_archive.csv";
    EXPECT_EQ(slurp(one / archive), slurp(two / archive)) << algo;
    EXPECT_EQ(slurp(one / "metrics.csv"), slurp(two / "metrics.csv")) << algo;
  }
}

TEST_F(RedarmBaselines, BadValuesAreOneLineErrors) {
  const std::string out = " --out " + (dir_ / "run").string();
  expect_error("--algo me --me-batch 0 --budget 10" + out, "--me-batch");
  expect_error("--algo me --me-initial 0 --budget 10" + out, "--me-initial");
  expect_error("--algo cmame --cmame-emitters 0 --budget 10" + out, "--cmame-emitters");
  expect_error("--algo cmame --cmame-population 1 --budget 10" + out, "--cmame-population");
  expect_error("--algo cmame --cmame-sigma0 -1 --budget 10" + out, "--cmame-sigma0");
  expect_error("--algo cmame --cmame-ranking best --budget 10" + out, "--cmame-ranking");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

// CMA-ME's sizes are each in range, but together they may need more memory
// than there is: refused by name as bad input, not a bare std::bad_alloc.
TEST_F(RedarmBaselines, CmaMeSizesThatCannotBeAllocatedAreRefusedByName) {
  const std::string out = " --out " + (dir_ / "run").string();
  expect_error("--algo cmame --cmame-emitters 1000000000 --budget 10" + out, "--cmame-emitters 1000000000");
  expect_error("--algo cmame --cmame-population 2147483647 --budget 10" + out, "--cmame-population 2147483647");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

TEST_F(HardmazeBaselines, EachRunsAShortExperiment) {
  for (const std::string algo : {"nsga2", "me", "cmame"}) {
    const auto out = dir_ / algo;
    const Result result = run("--algo " + algo + " --budget 700 --episode-steps 300 --seed 2 --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_EQ(summary["evaluations"], 700);
    EXPECT_EQ(summary["task"], "hardmaze");
    const std::string archive = algo == "nsga2" ? "novelty_archive.csv" : "elite_archive.csv";
    EXPECT_NE(csv_header(slurp(out / archive)).find("g62,bd_x,bd_y"), std::string::npos) << algo;
  }
}

}  // namespace
}  // namespace serene
