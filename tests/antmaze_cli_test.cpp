// serene_antmaze as a researcher runs it: replay of golden genomes with the
// torso's world position, a short experiment, a bad model file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "support/golden_csv.hpp"
#include "support/task_binary_test.hpp"
#include "experiment/files/csv.hpp"
#include "tasks/antmaze/ant_model.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;
using serene::testing::slurp;

class AntmazeBinary : public serene::testing::TaskBinaryTest {
 protected:
  AntmazeBinary() : TaskBinaryTest(SERENE_ANTMAZE_BINARY, "serene_antmaze") {}
};

TEST_F(AntmazeBinary, ReplayWritesTheTorsosWorldPosition) {
  // Golden rows 0, 2 and 4: ids 0-2 at 300 steps, started without noise.
  const auto golden = serene::testing::read_golden("antmaze_golden.csv");
  const GenomeMatrix genomes = golden.genomes();
  const std::size_t rows[] = {0, 2, 4};
  std::ostringstream text;
  for (std::size_t r : rows)
    for (std::size_t g = 0; g < genomes.genome_size(); ++g)
      text << format_exact(genomes.row(r)[g]) << (g + 1 < genomes.genome_size() ? ',' : '\n');
  const auto input = write_file("genomes.csv", text.str());
  const auto output = dir_ / "replay.csv";
  const auto result = run("--eval " + input.string() + " --episode-steps 300 --reset-noise off --threads 2 --out " +
                          output.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<CsvRow> csv = read_csv(output.string());
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0].fields, (std::vector<std::string>{"bd_x", "bd_y", "reward", "area", "x", "y"}));
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("golden row " + std::to_string(rows[k]));
    ASSERT_EQ(golden.number(rows[k], "steps"), 300);
    const auto& f = csv[k + 1].fields;
    EXPECT_EQ(std::stod(f[4]), golden.number(rows[k], "x"));
    EXPECT_EQ(std::stod(f[5]), golden.number(rows[k], "y"));
    EXPECT_EQ(std::stod(f[0]), (golden.number(rows[k], "x") - 5) / 70);
    EXPECT_EQ(f[3], "-1");
  }
}

// The ant's reset noise is drawn from --seed, so a replay takes --seed (the
// run's, to replay its outcomes) where the other tasks refuse it.
TEST_F(AntmazeBinary, ReplayTakesTheSeedOfTheResetNoise) {
  const GenomeMatrix genomes = serene::testing::read_golden("antmaze_golden.csv").genomes();
  std::string row;
  for (std::size_t g = 0; g < genomes.genome_size(); ++g) row += (g ? "," : "") + format_exact(genomes.row(0)[g]);
  const std::string replay = "--eval " + write_file("genomes.csv", row + "\n").string() + " --episode-steps 5 ";
  const auto replayed = [&](const std::string& seed) {
    const auto output = dir_ / ("seed" + seed + ".csv");
    const auto result = run(replay + "--seed " + seed + " --out " + output.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return slurp(output);
  };
  EXPECT_NE(replayed("1"), replayed("2"));
  expect_error(replay + "--budget 6 --out " + (dir_ / "r.csv").string(), "only a search reads --budget");
}

TEST_F(AntmazeBinary, AShortExperimentRecordsTheTaskSettings) {
  const auto out = dir_ / "run";
  const auto result =
      run("--algo ns --budget 6 --pop-size 2 --episode-steps 5 --seed 3 --threads 2 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["evaluations"], 6);
  EXPECT_EQ(summary["task"], "antmaze");
  const auto config = nlohmann::json::parse(slurp(out / "config.json"));
  EXPECT_EQ(config["problem"]["genome_size"], 574);
  EXPECT_EQ(config["problem"]["bd_lower"], nlohmann::json::array({-0.5, -0.5}));
  EXPECT_EQ(config["episode_steps"], 5);
  const auto& task = config["task_settings"];
  EXPECT_EQ(task["backend"], "mujoco");
  EXPECT_EQ(task["reset_noise"], "on");
  EXPECT_EQ(task["frame_skip"], 5);
  ASSERT_EQ(task["reward_areas"].size(), 2u);
  EXPECT_DOUBLE_EQ(task["reward_areas"][0][0].get<double>(), 30.0 / 70);
  EXPECT_DOUBLE_EQ(task["reward_areas"][0][1].get<double>(), -30.0 / 70);
  EXPECT_DOUBLE_EQ(task["reward_areas"][1][0].get<double>(), -30.0 / 70);
  EXPECT_DOUBLE_EQ(task["reward_areas"][1][2].get<double>(), 3.0 / 70);
}

TEST_F(AntmazeBinary, ABadModelIsAOneLineError) {
  const auto not_xml = write_file("ant.xml", "this is not MJCF\n<<<\n");
  expect_error("--model " + not_xml.string() + " --budget 10 --out " + (dir_ / "run").string(),
               "cannot load ant model " + not_xml.string());
  const auto ball = write_file("ball.xml", "<mujoco><worldbody><body><joint type='free'/><geom size='1'/></body>"
                                           "</worldbody></mujoco>\n");
  expect_error("--model " + ball.string() + " --budget 10 --out " + (dir_ / "run").string(), "8 motors");
  expect_error("--reset-noise maybe --budget 10 --out " + (dir_ / "run").string(), "--reset-noise");
  expect_error("--backend bullet --budget 10 --out " + (dir_ / "run").string(), "--backend");
  // The original geometry's dynamic pairs hold the ellipsoid above the maze.
  expect_error("--backend soa --model " + antmaze::box_walls_model_path() + " --budget 10 --out " +
                   (dir_ / "run").string(),
               "the SoA ant backend does not simulate the geom types of");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "run"));
}

// A search on the SoA backend records it, and its run resumes on it.
TEST_F(AntmazeBinary, TheSoaBackendIsRecordedAndResumed) {
  const auto out = dir_ / "soa";
  const std::string flags = "--algo ns --budget 12 --pop-size 4 --episode-steps 20 --seed 4 --threads 2 --backend soa ";
  ASSERT_EQ(run(flags + "--checkpoint-every 4 --out " + out.string()).exit_code, 0);
  const auto config = nlohmann::json::parse(slurp(out / "config.json"));
  EXPECT_EQ(config["task_settings"]["backend"], "soa");
  const std::string whole = slurp(out / "metrics.csv");
  std::filesystem::remove(out / "summary.json");
  const auto resumed = run("--resume " + out.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(slurp(out / "metrics.csv"), whole);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "config.json")), config);
}

TEST_F(AntmazeBinary, AFatalMujocoErrorFailsItsRunAloneWithOneLine) {
  // nstack 1000 overflows MuJoCo's stack within the first control steps.
  std::string xml = slurp(antmaze::default_model_path());
  const std::size_t stack = xml.find("nstack=\"100000\"");
  ASSERT_NE(stack, std::string::npos);
  xml.replace(stack, 15, "nstack=\"1000\"");
  const fs::path model = write_file("small_stack.xml", xml);
  const std::string run_flags = " --pop-size 2 --episode-steps 20 --model " + model.string();
  const std::string expected = "antmaze: MuJoCo fatal error: Stack overflow";

  // Alone: exit 1 (found while running), one line; nothing read from stdin,
  // no MUJOCO_LOG.TXT in the working folder.
  const Result alone = run_command("cd " + dir_.string() + " && " + binary_ + " --algo rnd --budget 4 --threads 2" +
                                   run_flags + " --out " + (dir_ / "run").string());
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_EQ(alone.err, "serene_antmaze: error: " + expected + "\n");
  EXPECT_EQ(alone.out.find("Press Enter"), std::string::npos) << alone.out;
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));

  // Two runs side by side in one campaign: each fails with its own line and
  // the campaign lives on to report both.
  const Result campaign = run_command("cd " + dir_.string() + " && " + SERENE_CAMPAIGN_BINARY +
                                      " --tasks antmaze --algos rnd --seeds 1-2 --budget 4 --threads 2 --out " +
                                      (dir_ / "campaign").string() + " --" + run_flags);
  EXPECT_EQ(campaign.exit_code, 1);
  EXPECT_EQ(serene::testing::occurrences(campaign.err, "serene_antmaze: error: " + expected + "\n"), 2u)
      << campaign.err;
  EXPECT_EQ(serene::testing::occurrences(campaign.out, "failed (exit 1)"), 2u) << campaign.out;
  // Both runs were in flight: they end, and are listed, in either order.
  EXPECT_NE(campaign.err.find("serene_campaign: error: failed: antmaze rnd seed "), std::string::npos) << campaign.err;
  EXPECT_NE(campaign.err.find("(2 runs: 0 done, 0 skipped, 2 failed, 0 not started)"), std::string::npos)
      << campaign.err;
  EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
}

}  // namespace
}  // namespace serene
