// HardMaze from a task file (docs/task_files.md): the reader's defaults and
// checks, a file of the reference scene giving the default run's files, a
// moved goal moving the rewards, and the task kept in config.json for
// --resume and serene_campaign.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/json_fields.hpp"
#include "experiment/files/csv.hpp"
#include "support/folder_snapshot.hpp"
#include "support/golden_csv.hpp"
#include "support/task_binary_test.hpp"
#include "tasks/hardmaze/hardmaze_task.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using hardmaze::HardmazeTask;
using nlohmann::json;
using serene::testing::folder_contents;
using serene::testing::slurp;

const std::string kExamples = SERENE_HARDMAZE_EXAMPLES_DIR;
const std::string kShippedMap = (fs::path(kExamples) / "../assets/maze_hard.pbm").lexically_normal().string();

std::string refusal_of(const json& document) {
  try {
    hardmaze::hardmaze_task_from_json(document, "");
  } catch (const JsonFieldError& error) {
    return error.what();
  }
  return "accepted";
}
std::string refusal(const std::string& document) { return refusal_of(json::parse(document)); }

TEST(HardmazeTaskFile, AnEmptyDocumentIsTheReferenceScene) {
  const HardmazeTask task = hardmaze::hardmaze_task_from_json(json::object(), "");
  EXPECT_EQ(task.map, "");
  EXPECT_EQ(task.map_pixels(), hardmaze::kMapPixels);
  EXPECT_EQ(task.network().genome_size(), hardmaze::kNetwork.genome_size());
  EXPECT_EQ(task.laser_angles_degrees, (std::vector<double>{45, 0, -45}));
  ASSERT_EQ(task.reward_areas.size(), hardmaze::kRewardAreas.size());
  for (std::size_t a = 0; a < task.reward_areas.size(); ++a) {
    EXPECT_EQ(task.reward_areas[a].x, hardmaze::kRewardAreas[a].x);
    EXPECT_EQ(task.reward_areas[a].radius, hardmaze::kRewardAreas[a].radius);
  }
}

TEST(HardmazeTaskFile, ItsJsonReadsBackToTheSameTask) {
  const HardmazeTask task = hardmaze::hardmaze_task_from_json(
      json::parse(R"({"world_size": 1200, "start": {"x": 10.5, "y": 20, "theta_degrees": -30},
                      "laser_range": 70, "lasers": [{"angle_degrees": 12.25}],
                      "reward_areas": [{"x": 1, "y": 2, "radius": 3}], "map": "m.pbm"})"),
      "/base");
  EXPECT_EQ(task.map, "/base/m.pbm");
  EXPECT_EQ(task.map_pixels(), 400);
  EXPECT_EQ(task.network().inputs, 3);
  EXPECT_EQ(hardmaze::hardmaze_task_json(hardmaze::hardmaze_task_from_json(hardmaze::hardmaze_task_json(task), "")),
            hardmaze::hardmaze_task_json(task));
}

TEST(HardmazeTaskFile, EachBadFieldIsNamedByItsPath) {
  EXPECT_EQ(refusal("[1]"), "the document: not an object");
  EXPECT_EQ(refusal(R"({"walls": 1})"), "walls: unknown field");
  EXPECT_EQ(refusal(R"({"world_size": "600"})"), "world_size: not a number");
  // JSON text has no NaN, but a document built in code (another front end) may.
  EXPECT_EQ(refusal_of(json{{"world_size", std::nan("")}}), "world_size: not finite");
  EXPECT_EQ(refusal(R"({"world_size": 0})"), "world_size: must be in [24, 6000], got 0");
  EXPECT_NE(refusal(R"({"world_size": 610})").find("world_size: must be a multiple of 24"), std::string::npos);
  EXPECT_EQ(refusal(R"({"start": {"x": 700, "y": 1}})"), "start.x: must be in [0, 600], got 700");
  EXPECT_EQ(refusal(R"({"start": {"x": 1}})"), "start.y: missing");
  EXPECT_EQ(refusal(R"({"start": {"x": 1, "y": 1, "z": 0}})"), "start.z: unknown field");
  EXPECT_EQ(refusal(R"({"laser_range": 0})"), "laser_range: must be in (0, 120], got 0");
  EXPECT_EQ(refusal(R"({"lasers": []})"), "lasers: must have 1 to 16 items, got 0");
  EXPECT_EQ(refusal(R"({"lasers": [{"angle_degrees": 1}, {"angle_degrees": "x"}]})"),
            "lasers[1].angle_degrees: not a number");
  EXPECT_EQ(refusal(R"({"lasers": [3]})"), "lasers[0]: not an object");
  EXPECT_EQ(refusal(R"({"reward_areas": [{"x": 1, "y": 2, "radius": 0}]})"),
            "reward_areas[0].radius: must be in (0, 600], got 0");
  EXPECT_EQ(refusal(R"({"reward_areas": {"x": 1}})"), "reward_areas: not an array");
  EXPECT_EQ(refusal(R"({"map": 3})"), "map: not a string");
  // A smaller world holds its areas too.
  EXPECT_EQ(refusal(R"({"world_size": 240, "reward_areas": [{"x": 300, "y": 2, "radius": 1}]})"),
            "reward_areas[0].x: must be in [0, 240], got 300");
}

// A number next to the double limits (a subnormal, the largest double) is
// named in its refusal like any other, not a crash while the message is written.
TEST(HardmazeTaskFile, NumbersAtTheDoubleLimitsAreRefusedByName) {
  EXPECT_EQ(refusal(R"({"world_size": 1e-310})"), "world_size: must be in [24, 6000], got 1e-310");
  EXPECT_EQ(refusal(R"({"laser_range": 1.7976931348623157e308})"),
            "laser_range: must be in (0, 120], got 1.7976931348623157e+308");
  EXPECT_EQ(refusal(R"({"reward_areas": [{"x": 1, "y": 2, "radius": -5e-324}]})"),
            "reward_areas[0].radius: must be in (0, 600], got -5e-324");
}

class HardmazeTaskFileBinary : public serene::testing::TaskBinaryTest {
 protected:
  HardmazeTaskFileBinary() : TaskBinaryTest(SERENE_HARDMAZE_BINARY, "serene_hardmaze") {}

  // Every run file; config.json without its task-file record, summary.json without timing.
  std::map<std::string, std::string> run_files(const fs::path& run) const {
    std::map<std::string, std::string> files = folder_contents(run);
    json config = json::parse(files.at("config.json"));
    config["task_settings"].erase("task_file");
    files["config.json"] = config.dump();
    json summary = json::parse(files.at("summary.json"));
    for (const char* timing : {"wall_seconds", "evaluation_seconds", "evaluations_per_second"}) summary.erase(timing);
    files["summary.json"] = summary.dump();
    return files;
  }
  // The golden genomes alone, as a genome file.
  fs::path golden_genomes() const {
    return write_file("genomes.csv",
                      serene::testing::genome_rows_text(serene::testing::read_golden("hardmaze_golden.csv").genomes()));
  }
  std::vector<CsvRow> replay(const std::string& flags, const std::string& name) const {
    const fs::path out = dir_ / name;
    const auto result = run("--eval " + golden_genomes().string() + " " + flags + " --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return read_csv(out.string());
  }
};

const std::string kShortRun = "--algo ns --budget 300 --episode-steps 300 --seed 2";

TEST_F(HardmazeTaskFileBinary, TheReferenceSceneFileGivesTheDefaultRunFiles) {
  ASSERT_EQ(run(kShortRun + " --out " + (dir_ / "default").string()).exit_code, 0);
  const std::string file = kExamples + "/reference_maze.json";
  const auto result = run(kShortRun + " --task-file " + file + " --out " + (dir_ / "file").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(run_files(dir_ / "file"), run_files(dir_ / "default"));
  const json config = json::parse(slurp(dir_ / "file" / "config.json"));
  EXPECT_EQ(config["task_settings"]["task_file"]["path"], file);
  EXPECT_EQ(config["task_settings"]["task_file"]["task"]["reward_areas"].size(), 2u);
}

TEST_F(HardmazeTaskFileBinary, RewardsFollowAMovedGoal) {
  const auto reference = replay("", "default.csv");
  const auto moved = replay("--task-file " + kExamples + "/moved_goal.json", "moved.csv");
  const HardmazeTask task = hardmaze::read_hardmaze_task_file(kExamples + "/moved_goal.json");
  ASSERT_EQ(moved.size(), reference.size());
  int rewarded = 0, rewarded_before = 0;
  for (std::size_t r = 1; r < moved.size(); ++r) {
    const auto& f = moved[r].fields;
    // Same maze, same start: the same final pose; only the goal moved.
    EXPECT_EQ(std::vector<std::string>(f.begin() + 4, f.end()),
              std::vector<std::string>(reference[r].fields.begin() + 4, reference[r].fields.end()));
    const RewardOutcome outcome = score_point(task.reward_areas, std::stod(f[4]), std::stod(f[5]));
    EXPECT_DOUBLE_EQ(std::stod(f[2]), outcome.reward) << "row " << r;
    EXPECT_EQ(std::stoi(f[3]), outcome.area) << "row " << r;
    rewarded += outcome.area == 0;
    rewarded_before += std::stoi(reference[r].fields[3]) >= 0;
  }
  EXPECT_GT(rewarded, 0);
  EXPECT_NE(rewarded, rewarded_before);
}

TEST_F(HardmazeTaskFileBinary, TheLaserCountSetsTheGenomeSize) {
  const auto file = write_file("five.json", R"({"lasers": [{"angle_degrees": 90}, {"angle_degrees": 45},
      {"angle_degrees": 0}, {"angle_degrees": -45}, {"angle_degrees": -90}]})");
  const auto result = run(kShortRun + " --task-file " + file.string() + " --out " + (dir_ / "run").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json config = json::parse(slurp(dir_ / "run" / "config.json"));
  NetworkShape shape = hardmaze::kNetwork;
  shape.inputs = 7;
  EXPECT_EQ(config["problem"]["genome_size"], shape.genome_size());
  EXPECT_NE(config["problem"]["genome_size"], hardmaze::kNetwork.genome_size());
}

TEST_F(HardmazeTaskFileBinary, ResumeRebuildsTheTaskFromConfigJson) {
  const auto file = write_file("goal.json", slurp(kExamples + "/moved_goal.json"));
  // The copy's relative map now points nowhere: give the map absolutely.
  json document = json::parse(slurp(file));
  document["map"] = kShippedMap;
  write_file("goal.json", document.dump());
  const std::string flags = kShortRun + " --task-file " + file.string() + " --checkpoint-every 100";
  ASSERT_EQ(run(flags + " --out " + (dir_ / "whole").string()).exit_code, 0);
  ASSERT_EQ(run(flags + " --out " + (dir_ / "cut").string()).exit_code, 0);
  for (const auto& entry : fs::directory_iterator(dir_ / "cut"))
    if (entry.path().filename() != "config.json" && entry.path().filename() != "checkpoint.bin") fs::remove(entry.path());
  fs::remove(file);  // the task must come from config.json now
  const auto resumed = run("--resume " + (dir_ / "cut").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  auto whole = run_files(dir_ / "whole"), cut = run_files(dir_ / "cut");
  whole.erase("checkpoint.bin");
  cut.erase("checkpoint.bin");
  EXPECT_EQ(cut, whole);
  EXPECT_NE(slurp(dir_ / "cut" / "config.json").find("task_file"), std::string::npos);
}

TEST_F(HardmazeTaskFileBinary, ACampaignPassesTheFileToItsRuns) {
  const std::string file = kExamples + "/moved_goal.json";
  const auto campaign = run_command(std::string(SERENE_CAMPAIGN_BINARY) + " --tasks hardmaze --algos rnd --seeds 1 --budget 200 --out " +
                                    (dir_ / "c").string() + " -- --episode-steps 100 --task-file " + file);
  ASSERT_EQ(campaign.exit_code, 0) << campaign.err;
  const auto alone = run("--algo rnd --seed 1 --budget 200 --episode-steps 100 --task-file " + file + " --out " +
                         (dir_ / "alone").string());
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const fs::path in_campaign = dir_ / "c" / "hardmaze" / "rnd" / "seed_1";
  EXPECT_EQ(folder_contents(in_campaign, ".csv"), folder_contents(dir_ / "alone", ".csv"));
  EXPECT_EQ(json::parse(slurp(in_campaign / "config.json"))["task_settings"],
            json::parse(slurp(dir_ / "alone" / "config.json"))["task_settings"]);
}

TEST_F(HardmazeTaskFileBinary, ABadFileIsOneLineNamingTheField) {
  const auto file = write_file("maze.json", R"({"lasers": [{"angle_degrees": 0}, {"angle_degrees": null}]})");
  expect_error("--task-file " + file.string() + " --budget 10 --out " + (dir_ / "run").string(),
               "task file " + file.string() + ": lasers[1].angle_degrees: not a number");
  expect_error("--task-file " + (dir_ / "none.json").string() + " --budget 10 --out " + (dir_ / "run").string(),
               "none.json: cannot read it");
  expect_error("--task-file /dev/zero --budget 10 --out " + (dir_ / "run").string(),
               "task file /dev/zero: longer than 1048576 bytes");
  const auto not_json = write_file("broken.json", "{\"lasers\": [");
  expect_error("--task-file " + not_json.string() + " --budget 10 --out " + (dir_ / "run").string(), "not JSON");
  const auto walled = write_file("walled.json", R"({"map": ")" + kShippedMap + R"(", "start": {"x": 1, "y": 1}})");
  expect_error("--task-file " + walled.string() + " --budget 10 --out " + (dir_ / "run").string(),
               ": map: map " + kShippedMap + ": the robot's start (1, 1, radius 10) touches a wall");
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

// The binary and a campaign refuse a number at the double limits with one
// line naming the field (exit code 2), as any other bad field.
TEST_F(HardmazeTaskFileBinary, ANumberAtTheDoubleLimitsIsAOneLineError) {
  const auto file = write_file("tiny.json", R"({"world_size": 1e-310})");
  expect_error("--task-file " + file.string() + " --budget 10 --out " + (dir_ / "run").string(),
               "task file " + file.string() + ": world_size: must be in [24, 6000], got 1e-310");
  const auto campaign = run_command(std::string(SERENE_CAMPAIGN_BINARY) +
                                    " --tasks hardmaze --algos rnd --seeds 1 --budget 10 --out " +
                                    (dir_ / "c").string() + " -- --task-file " + file.string());
  EXPECT_EQ(campaign.exit_code, 2);
  EXPECT_NE(campaign.err.find("world_size: must be in [24, 6000], got 1e-310"), std::string::npos) << campaign.err;
  EXPECT_FALSE(fs::exists(dir_ / "run"));
  EXPECT_FALSE(fs::exists(dir_ / "c"));
}

// A campaign reads its task file again for every run it starts: one whose
// file changed since campaign.json recorded the task would hold runs of two
// tasks under one record. Resumed or extended, it is refused, naming the change.
TEST_F(HardmazeTaskFileBinary, ACampaignRefusesATaskFileChangedSinceItsRecord) {
  const auto file = write_file("goal.json", R"({"reward_areas": [{"x": 150, "y": 450, "radius": 100}]})");
  const std::string grid = std::string(SERENE_CAMPAIGN_BINARY) + " --tasks hardmaze --algos rnd --budget 20 --out " +
                           (dir_ / "c").string();
  const std::string flags = " -- --episode-steps 20 --task-file " + file.string();
  ASSERT_EQ(run_command(grid + " --seeds 1" + flags).exit_code, 0);
  write_file("goal.json", R"({"reward_areas": [{"x": 450, "y": 150, "radius": 100}]})");
  for (const char* seeds : {" --seeds 1", " --seeds 1-2 --extend"}) {
    const auto refused = run_command(grid + std::string(seeds) + flags);
    EXPECT_EQ(refused.exit_code, 2) << seeds;
    EXPECT_EQ(std::count(refused.err.begin(), refused.err.end(), '\n'), 1) << refused.err;
    EXPECT_NE(refused.err.find("campaign.json records other settings of task hardmaze"), std::string::npos)
        << refused.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "c" / "hardmaze" / "rnd" / "seed_2"));
}

}  // namespace
}  // namespace serene
