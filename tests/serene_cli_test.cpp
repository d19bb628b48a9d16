// `serene_redarm --algo serene` as a researcher runs it: its extra files,
// columns and flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiment/files/csv.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

// Raises best[area] to each rewarded policy's reward in an archive file.
void raise_to_archive_rewards(const fs::path& archive, std::vector<double>& best) {
  const std::vector<CsvRow> rows = read_csv(archive.string());
  const std::vector<std::string>& header = rows.at(0).fields;
  const std::size_t reward = std::find(header.begin(), header.end(), "reward") - header.begin();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double value = std::stod(rows[r].fields.at(reward));
    const int area = std::stoi(rows[r].fields.at(reward + 1));
    if (area >= 0 && value > 0) best.at(area) = std::max(best[area], value);
  }
}

// Raises each cell's best in `best` (cell -> reward, on a 50 x 50 grid over
// the BD bounds) to the rewarded policies of an archive file.
void raise_to_cell_rewards(const fs::path& archive, const nlohmann::json& problem, std::map<long, double>& best) {
  const std::vector<CsvRow> rows = read_csv(archive.string());
  const std::vector<std::string>& header = rows.at(0).fields;
  const std::size_t bd_x = std::find(header.begin(), header.end(), "bd_x") - header.begin();
  const auto lower = problem["bd_lower"].get<std::vector<double>>(), upper = problem["bd_upper"].get<std::vector<double>>();
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const double value = std::stod(rows[r].fields.at(bd_x + 2));
    if (std::stoi(rows[r].fields.at(bd_x + 3)) < 0 || value <= 0) continue;
    long cell = 0;
    for (int d = 0; d < 2; ++d) {
      const double bd = std::stod(rows[r].fields.at(bd_x + d));
      cell = cell * 50 + std::clamp(static_cast<long>(std::floor((bd - lower[d]) / (upper[d] - lower[d]) * 50)), 0L, 49L);
    }
    best[cell] = std::max(best[cell], value);
  }
}

// Runs serene_redarm with `arguments`, stdout and stderr into `dir`; the exit code.
int run_redarm(const std::string& arguments, const fs::path& dir) {
  const std::string command = std::string(SERENE_REDARM_BINARY) + " " + arguments + " >" +
                              (dir / "stdout.txt").string() + " 2>" + (dir / "stderr.txt").string() + " </dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class SereneBinary : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("serene_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SereneBinary, RunWritesTheRewardArchiveTheEmitterLogAndThePhases) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(run_redarm("--algo serene --budget 3000 --seed 1 --threads 2 --out " + out.string(), dir_), 0)
      << read_text(dir_ / "stderr.txt");
  EXPECT_EQ(first_line(read_text(out / "reward_archive.csv")), first_line(read_text(out / "novelty_archive.csv")));
  const std::string emitters = read_text(out / "emitters.csv");
  EXPECT_EQ(first_line(emitters),
            "emitter,ancestor_evaluation,ancestor_bd_x,ancestor_bd_y,ancestor_reward,area,sigma,ancestor_novelty,"
            "bootstrap_improvement,improvement,generations,evaluations,best_reward,novelty_candidates,ending");
  EXPECT_GT(std::count(emitters.begin(), emitters.end(), '\n'), 1);
  // The common columns first, unchanged; the phases appended.
  EXPECT_EQ(first_line(read_text(out / "metrics.csv")),
            "evaluations,coverage,coverage_exploration,uniformity,max_reward_area_0,max_reward_area_1,"
            "max_reward_area_2,max_reward_archive_area_0,max_reward_archive_area_1,max_reward_archive_area_2,"
            "qd_score,evals_exploration,evals_area_0,evals_area_1,evals_area_2,"
            "evals_phase_exploration,evals_phase_bootstrap,evals_phase_emitter");

  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const auto& phases = summary["evals_per_phase"];
  EXPECT_EQ(phases["exploration"].get<long>() + phases["bootstrap"].get<long>() + phases["emitter"].get<long>(), 3000);
  EXPECT_GT(phases["bootstrap"].get<long>(), 0);
  // The paper's readings: max reward over both returned archives; coverage
  // without the emitters' evaluations.
  std::vector<double> archive_best(3, 0.0);
  raise_to_archive_rewards(out / "novelty_archive.csv", archive_best);
  raise_to_archive_rewards(out / "reward_archive.csv", archive_best);
  EXPECT_EQ(summary["max_reward_archive_per_area"].get<std::vector<double>>(), archive_best);
  EXPECT_GT(*std::max_element(archive_best.begin(), archive_best.end()), 0.0);
  // The QD score: each cell's best reward over both archives, summed in cell order.
  const auto config_problem = nlohmann::json::parse(read_text(out / "config.json"))["problem"];
  std::map<long, double> cell_best;
  raise_to_cell_rewards(out / "novelty_archive.csv", config_problem, cell_best);
  raise_to_cell_rewards(out / "reward_archive.csv", config_problem, cell_best);
  double score = 0;
  for (const auto& [cell, reward] : cell_best) score += reward;
  EXPECT_GT(cell_best.size(), 1u);
  EXPECT_EQ(summary["qd_score"].get<double>(), score);
  for (int a = 0; a < 3; ++a)
    EXPECT_LE(summary["max_reward_archive_per_area"][a].get<double>(), summary["max_reward_per_area"][a].get<double>());
  EXPECT_LE(summary["coverage_exploration"].get<double>(), summary["coverage"].get<double>());
  EXPECT_GT(summary["coverage_exploration"].get<double>(), 0.0);
  EXPECT_GT(summary["algorithm_summary"]["emitters"].get<double>(), 0);
  EXPECT_GT(summary["archives"]["reward_archive"]["size"].get<long>(), 0);
  const auto config = nlohmann::json::parse(read_text(out / "config.json"));
  const auto& settings = config["algorithm_settings"]["serene"];
  EXPECT_EQ(settings["chunk"], 1000);
  EXPECT_EQ(settings["emitter_population"], 6);
  EXPECT_EQ(settings["bootstrap_generations"], 6);
  EXPECT_EQ(settings["stagnation_window"], 880);  // 120 + 20 * 228 / 6
  EXPECT_EQ(settings["novelty_exclusion"], "identity");
}

TEST_F(SereneBinary, FlagsAreDocumentedAndChecked) {
  ASSERT_EQ(run_redarm("--help", dir_), 0);
  const std::string help = read_text(dir_ / "stdout.txt");
  for (const char* flag : {"serene", "--chunk-size", "--emitter-pop-size", "--bootstrap-generations",
                           "--stagnation-window", "--novelty-exclusion", "--emitter-sigma-at", "--emitter-sigma-scale",
                           "--bootstrap-rule",
                           "--improvement-baseline", "--parallel-emitters"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
  for (const char* bad : {"--chunk-size 2", "--emitter-pop-size 0", "--bootstrap-generations 1",
                          "--stagnation-window 39", "--novelty-exclusion closest", "--emitter-sigma-at later",
                          "--emitter-sigma-scale both",
                          "--bootstrap-rule both", "--improvement-baseline never", "--parallel-emitters 0",
                          "--parallel-emitters -1", "--parallel-emitters 1.5",
                          "--parallel-emitters 99999999999999999999999"}) {
    EXPECT_EQ(run_redarm(std::string("--algo serene --budget 100 ") + bad + " --out " + (dir_ / "bad").string(), dir_), 2)
        << bad;
    const std::string error = read_text(dir_ / "stderr.txt");
    EXPECT_EQ(error.rfind("serene_redarm: error: ", 0), 0u) << error;
    EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 1) << error;
    EXPECT_FALSE(fs::exists(dir_ / "bad"));
  }
}

}  // namespace
}  // namespace serene
