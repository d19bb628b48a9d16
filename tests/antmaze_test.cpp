// The ant maze against the original MuJoCo runs (tests/data/README.md, "Ant maze"),
// and the evaluator's threads and reset noise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "engine/random.hpp"
#include "support/golden_csv.hpp"
#include "support/thread_identity.hpp"
#include "tasks/antmaze/antmaze_evaluator.hpp"

namespace serene::antmaze {
namespace {

using serene::testing::GoldenTable;
using serene::testing::read_golden;

std::shared_ptr<const AntModel> shipped_model() {
  static const auto model = std::make_shared<const AntModel>(default_model_path());
  return model;
}

// The golden genomes (ids 0..27) and the golden rows run for `steps`.
struct GoldenRuns {
  GenomeMatrix genomes;
  std::vector<std::size_t> rows;
};

GoldenRuns golden_runs(const GoldenTable& golden, int steps) {
  const GenomeMatrix all = golden.genomes();
  GoldenRuns runs{GenomeMatrix(0, all.genome_size()), {}};
  for (std::size_t r = 0; r < golden.rows.size(); ++r)
    if (golden.number(r, "steps") == steps) {
      runs.genomes.append_row(all.row(r));
      runs.rows.push_back(r);
    }
  return runs;
}

AntmazeSettings without_noise(int steps) {
  AntmazeSettings settings;
  settings.episode_steps = steps;
  settings.threads = 2;
  settings.reset_noise = false;
  return settings;
}

TEST(AntmazeGolden, TorsoOverTheFirstTenControlStepsOfAll28Genomes) {
  // Before the chaos sets in, any faithful model agrees to ~1e-12 (tests/data/README.md, "Ant maze").
  const GoldenTable golden = read_golden("antmaze_golden.csv");
  const GoldenTable trajectory = read_golden("antmaze_golden_traj.csv");
  const GoldenRuns runs = golden_runs(golden, 300);
  ASSERT_EQ(runs.genomes.rows(), 28u);
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  double observation[kObservationSize], actions[kMotors];
  AntSimulator ant(*shipped_model());
  int checked = 0;
  for (std::size_t k = 0; k < runs.genomes.rows(); ++k) {
    const double id = golden.number(runs.rows[k], "id");
    ant.reset(nullptr);
    for (int step = 1; step <= 10; ++step) {
      ant.observe(observation);
      controller.forward(runs.genomes.row(k), observation, actions, scratch.data());
      ant.step(actions);
      for (std::size_t t = 0; t < trajectory.rows.size(); ++t) {
        if (trajectory.number(t, "id") != id || trajectory.number(t, "step") != step) continue;
        SCOPED_TRACE("id " + std::to_string(id) + " step " + std::to_string(step));
        EXPECT_NEAR(ant.torso_x(), trajectory.number(t, "x"), 1e-9);
        EXPECT_NEAR(ant.torso_y(), trajectory.number(t, "y"), 1e-9);
        EXPECT_NEAR(ant.torso_z(), trajectory.number(t, "z"), 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 280);
}

// Exact: a 1e-14 change of the controls moves 26 of 48 ants by more than 0.1
// at step 300 (tests/data/README.md, "Ant maze"), so only bit-identical arithmetic matches. It holds
// with this MuJoCo (Debian's 2.2.2) and glibc's exp on an FMA-capable x86-64.
void expect_golden_final_positions(int steps, std::size_t expected_rows,
                                   std::shared_ptr<const AntModel> model = shipped_model()) {
  const GoldenTable golden = read_golden("antmaze_golden.csv");
  const GoldenRuns runs = golden_runs(golden, steps);
  ASSERT_EQ(runs.genomes.rows(), expected_rows);
  AntmazeEvaluator evaluator(std::move(model), without_noise(steps));
  Evaluations out;
  evaluator.evaluate(runs.genomes, out);
  for (std::size_t k = 0; k < runs.genomes.rows(); ++k) {
    SCOPED_TRACE("genome id " + golden.text(runs.rows[k], "id"));
    const double x = golden.number(runs.rows[k], "x"), y = golden.number(runs.rows[k], "y");
    EXPECT_EQ(out.final_state[2 * k], x);
    EXPECT_EQ(out.final_state[2 * k + 1], y);
    EXPECT_EQ(out.bd[2 * k], (x - 5) / 70);
    EXPECT_EQ(out.bd[2 * k + 1], (y - 5) / 70);
    EXPECT_EQ(out.area[k], -1);  // no random ant comes near a goal
    EXPECT_EQ(out.reward[k], 0);
  }
}

TEST(AntmazeGolden, All28FinalPositionsAfter300StepsBitIdentical) { expect_golden_final_positions(300, 28); }

// The original's geometry (every wall a box) gives the same doubles: no
// golden ant touches a wall.
TEST(AntmazeGolden, TheBoxWallsModelAfter300StepsBitIdentical) {
  expect_golden_final_positions(300, 28, std::make_shared<const AntModel>(box_walls_model_path()));
}

// About 6 s on 2 threads: 8 episodes of 3000 control steps.
TEST(AntmazeGoldenSlow, Ids0To7After3000StepsBitIdentical) { expect_golden_final_positions(3000, 8); }

GenomeMatrix random_genomes(std::size_t count, std::uint64_t seed) {
  return serene::testing::normal_genomes(count, kNetwork.genome_size(), seed);
}

TEST(AntmazeEvaluator, OneAndTwoThreadsAreBitIdentical) {
  serene::testing::expect_same_outcomes_on_one_and_two_threads(random_genomes(5, 21), [](int threads) {
    AntmazeSettings settings;
    settings.episode_steps = 100;
    settings.threads = threads;
    return std::make_unique<AntmazeEvaluator>(shipped_model(), settings);
  });
}

TEST(ResetNoise, TheOriginalsDistributionsDrawnFromTheSeed) {
  const ResetNoise noise = draw_reset_noise(3);
  ASSERT_EQ(noise.qpos.size(), 15u);
  ASSERT_EQ(noise.qvel.size(), 14u);
  for (double v : noise.qpos) EXPECT_LE(std::abs(v), 0.1);
  for (double v : noise.qvel) EXPECT_LT(std::abs(v), 0.6);  // 6 sigma
  EXPECT_EQ(draw_reset_noise(3).qpos, noise.qpos);
  EXPECT_EQ(draw_reset_noise(3).qvel, noise.qvel);
  EXPECT_NE(draw_reset_noise(4).qpos, noise.qpos);
}

TEST(ResetNoise, PerturbsTheStartStateBeforeTheFirstObservation) {
  const ResetNoise noise = draw_reset_noise(3);
  AntSimulator ant(*shipped_model());
  ant.reset(&noise);
  double observation[kObservationSize];
  ant.observe(observation);
  EXPECT_EQ(observation[0], to_bd(-25 + noise.qpos[0]));
  EXPECT_EQ(observation[1], to_bd(-25 + noise.qpos[1]));
  EXPECT_EQ(observation[2], 0.6 + noise.qpos[2]);
  // mj_forward normalises the perturbed orientation quaternion in place.
  const double quaternion[4] = {1 + noise.qpos[3], noise.qpos[4], noise.qpos[5], noise.qpos[6]};
  const double norm = std::sqrt(quaternion[0] * quaternion[0] + quaternion[1] * quaternion[1] +
                                quaternion[2] * quaternion[2] + quaternion[3] * quaternion[3]);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(observation[3 + k], quaternion[k] / norm, 1e-15);
  for (int i = 7; i < kPositions; ++i) EXPECT_EQ(observation[i], noise.qpos[i]);
  for (int i = 0; i < kVelocities; ++i) EXPECT_EQ(observation[kPositions + i], noise.qvel[i]);
  ant.reset(nullptr);
  ant.observe(observation);
  EXPECT_EQ(observation[0], to_bd(-25));
  EXPECT_EQ(observation[2], 0.6);
  EXPECT_EQ(observation[kPositions], 0);
}

TEST(AntmazeEvaluator, ResetNoiseIsTheSameForEveryEpisodeOfARun) {
  GenomeMatrix genomes = random_genomes(1, 22);
  genomes.append_row(genomes.row(0));
  AntmazeSettings settings;
  settings.episode_steps = 30;
  settings.threads = 2;
  settings.seed = 5;
  AntmazeEvaluator run(shipped_model(), settings);
  Evaluations first, again;
  run.evaluate(genomes, first);
  run.evaluate(genomes, again);
  EXPECT_EQ(first.final_state[0], first.final_state[2]);
  EXPECT_EQ(first.final_state[1], first.final_state[3]);
  EXPECT_EQ(first.final_state, again.final_state);

  Evaluations other_seed, quiet;
  settings.seed = 6;
  AntmazeEvaluator(shipped_model(), settings).evaluate(genomes, other_seed);
  EXPECT_NE(other_seed.final_state[0], first.final_state[0]);
  settings.reset_noise = false;
  AntmazeEvaluator(shipped_model(), settings).evaluate(genomes, quiet);
  EXPECT_NE(quiet.final_state[0], first.final_state[0]);
  EXPECT_NE(quiet.final_state[0], other_seed.final_state[0]);
}

TEST(AntmazeEvaluator, ANonFiniteControlIsAnError) {
  // MuJoCo would zero the controls and go on; the evaluator refuses.
  GenomeMatrix genomes = random_genomes(2, 23);
  genomes.row(1)[0] = std::numeric_limits<double>::quiet_NaN();
  AntmazeSettings settings;
  settings.episode_steps = 3;
  AntmazeEvaluator evaluator(shipped_model(), settings);
  Evaluations out;
  EXPECT_THROW(evaluator.evaluate(genomes, out), std::runtime_error);
  genomes.row(1)[0] = 0;
  EXPECT_NO_THROW(evaluator.evaluate(genomes, out));  // the reused simulator starts clean
}

TEST(AntmazeEvaluator, ProblemInfo) {
  const AntmazeEvaluator evaluator(shipped_model(), AntmazeSettings{});
  EXPECT_EQ(evaluator.problem().genome_size, 574u);
  EXPECT_EQ(evaluator.problem().bd_lower, (std::vector<double>{-0.5, -0.5}));
  EXPECT_EQ(evaluator.problem().bd_upper, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(evaluator.problem().reward_areas, 2);
  EXPECT_EQ(evaluator.final_state_columns(), (std::vector<std::string>{"x", "y"}));
}

}  // namespace
}  // namespace serene::antmaze
