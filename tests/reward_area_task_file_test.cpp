// The arm's and Curling's task files (docs/task_files.md): they move the
// reward areas only; the rewards follow them, the BDs do not change, and a bad
// file is one line naming the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/reward_area_fields.hpp"
#include "experiment/files/csv.hpp"
#include "support/golden_csv.hpp"
#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;

struct RewardAreaTask {
  const char* binary;
  const char* program;
  const char* golden;
  const char* moved_areas;  // inside the task's BD box
  const char* radius_error;
};

class RewardAreaTaskFile : public serene::testing::TaskBinaryTest,
                           public ::testing::WithParamInterface<RewardAreaTask> {
 protected:
  RewardAreaTaskFile() : TaskBinaryTest(GetParam().binary, GetParam().program) {}

  std::vector<CsvRow> replay(const std::string& flags, const std::string& name) const {
    const auto genomes = write_file(
        "genomes.csv", serene::testing::genome_rows_text(serene::testing::read_golden(GetParam().golden).genomes()));
    const fs::path out = dir_ / name;
    const auto result = run("--eval " + genomes.string() + " " + flags + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return read_csv(out.string());
  }
};

TEST_P(RewardAreaTaskFile, RewardsFollowTheFilesAreas) {
  const std::string areas = GetParam().moved_areas;
  const auto file = write_file("areas.json", "{\"reward_areas\": " + areas + "}");
  const auto reference = replay("", "default.csv");
  const auto moved = replay("--task-file " + file.string(), "moved.csv");
  const std::vector<RewardArea> moved_areas = reward_area_task_from_json(
      nlohmann::json::parse("{\"reward_areas\": " + areas + "}"), -10, 10);
  ASSERT_EQ(moved.size(), reference.size());
  int rewarded = 0, changed = 0;
  for (std::size_t r = 1; r < moved.size(); ++r) {
    const auto& f = moved[r].fields;
    EXPECT_EQ(f[0], reference[r].fields[0]);  // the same BD: only the areas moved
    EXPECT_EQ(f[1], reference[r].fields[1]);
    const RewardOutcome outcome = score_point(moved_areas, std::stod(f[0]), std::stod(f[1]));
    EXPECT_DOUBLE_EQ(std::stod(f[2]), outcome.reward) << "row " << r;
    EXPECT_EQ(std::stoi(f[3]), outcome.area) << "row " << r;
    rewarded += outcome.area >= 0;
    changed += f[3] != reference[r].fields[3];
  }
  EXPECT_GT(rewarded, 0);
  EXPECT_GT(changed, 0);
}

TEST_P(RewardAreaTaskFile, TheTaskFileIsRecordedAndABadOneIsOneLine) {
  const auto file = write_file("areas.json", "{\"reward_areas\": " + std::string(GetParam().moved_areas) + "}");
  const auto run_dir = dir_ / "run";
  const auto result = run("--algo rnd --budget 200 --episode-steps 50 --task-file " + file.string() + " --out " +
                          run_dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto config = nlohmann::json::parse(serene::testing::slurp(run_dir / "config.json"));
  EXPECT_EQ(config["task_settings"]["task_file"]["path"], file.string());
  EXPECT_EQ(config["task_settings"]["task_file"]["task"]["reward_areas"].size(),
            nlohmann::json::parse(GetParam().moved_areas).size());
  EXPECT_EQ(config["problem"]["reward_areas"], config["task_settings"]["task_file"]["task"]["reward_areas"].size());

  const auto bad = write_file("bad.json", R"({"reward_areas": [{"x": 0, "y": 0, "radius": -1}]})");
  expect_error("--task-file " + bad.string() + " --budget 10 --out " + (dir_ / "bad").string(),
               "task file " + bad.string() + ": " + GetParam().radius_error);
  const auto unknown = write_file("unknown.json", "{\"reward_areas\": " + std::string(GetParam().moved_areas) +
                                                      ", \"map\": \"maze.pbm\"}");
  expect_error("--task-file " + unknown.string() + " --budget 10 --out " + (dir_ / "bad").string(),
               "task file " + unknown.string() + ": map: unknown field");
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

INSTANTIATE_TEST_SUITE_P(
    ArmAndCurling, RewardAreaTaskFile,
    ::testing::Values(RewardAreaTask{SERENE_REDARM_BINARY, "serene_redarm", "redarm_golden.csv",
                                     R"([{"x": 0.5, "y": 0.5, "radius": 0.5}])",
                                     "reward_areas[0].radius: must be in (0, 1], got -1"},
                      RewardAreaTask{SERENE_CURLING_BINARY, "serene_curling", "curling_golden.csv",
                                     R"([{"x": 0, "y": 0, "radius": 1.3}, {"x": 1, "y": 1, "radius": 0.1}])",
                                     "reward_areas[0].radius: must be in (0, 2.7], got -1"}),
    [](const auto& info) { return std::string(info.param.program).substr(7); });

}  // namespace
}  // namespace serene
