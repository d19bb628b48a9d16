#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "support/golden_csv.hpp"
#include "support/thread_identity.hpp"
#include "tasks/redarm/arm_batch.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene::redarm {
namespace {

using serene::testing::read_golden;

// tests/data/README.md, "Redundant arm, 20 DoF": the arm is well conditioned, ULP-level differences (another
// libm's sin/cos/exp) stay below 1e-14 over an episode. 1e-12 leaves room
// for that and still catches any change of rule, which moves the end
// effector by at least ~1e-6 in a step.
constexpr double kTolerance = 1e-12;

Evaluations evaluate_golden(RewardMode mode, int threads = 1) {
  RedarmSettings settings;
  settings.reward_mode = mode;
  settings.threads = threads;
  RedarmEvaluator evaluator(settings);
  Evaluations out;
  evaluator.evaluate(read_golden("redarm_golden.csv").genomes(), out);
  return out;
}

TEST(RedarmGolden, FinalEndEffectorAndStopStepOfEveryGenome) {
  const auto golden = read_golden("redarm_golden.csv");
  const Evaluations out = evaluate_golden(RewardMode::final);
  ASSERT_EQ(out.size(), golden.rows.size());
  int exact = 0;
  for (std::size_t r = 0; r < golden.rows.size(); ++r) {
    SCOPED_TRACE("genome id " + golden.text(r, "id"));
    EXPECT_EQ(out.final_state[r], golden.number(r, "stop_step"));
    EXPECT_NEAR(out.bd[2 * r], golden.number(r, "x"), kTolerance);
    EXPECT_NEAR(out.bd[2 * r + 1], golden.number(r, "y"), kTolerance);
    exact += out.bd[2 * r] == golden.number(r, "x") && out.bd[2 * r + 1] == golden.number(r, "y");
  }
  RecordProperty("bit_exact_rows", exact);
}

TEST(RedarmGolden, RewardsInBothModes) {
  const auto golden = read_golden("redarm_golden.csv");
  for (RewardMode mode : {RewardMode::final, RewardMode::stop}) {
    const std::string suffix = mode == RewardMode::final ? "_final" : "_stop";
    const Evaluations out = evaluate_golden(mode);
    int rewarded = 0;
    for (std::size_t r = 0; r < golden.rows.size(); ++r) {
      SCOPED_TRACE("genome id " + golden.text(r, "id") + " mode" + suffix);
      EXPECT_EQ(out.area[r], golden.number(r, "area" + suffix));
      EXPECT_NEAR(out.reward[r], golden.number(r, "reward" + suffix), kTolerance);
      rewarded += out.reward[r] > 0;
    }
    // The golden set has one rewarded arm under `final` (id 26), none under `stop`.
    EXPECT_EQ(rewarded, mode == RewardMode::final ? 1 : 0);
  }
}

TEST(RedarmGolden, TrajectoriesStepByStep) {
  const auto golden = read_golden("redarm_golden.csv");
  const auto trajectory = read_golden("redarm_golden_traj.csv");
  const GenomeMatrix genomes = golden.genomes();
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  ArmBatch arms(4);
  double observation[kJoints], actions[kJoints];
  std::size_t checked = 0;
  for (std::size_t row = 0; row < trajectory.rows.size(); ++row) {
    const std::size_t id = static_cast<std::size_t>(trajectory.number(row, "id"));
    const int step = static_cast<int>(trajectory.number(row, "step"));
    SCOPED_TRACE("id " + std::to_string(id) + " step " + std::to_string(step));
    if (step > 0) {
      ASSERT_TRUE(arms.running(id));
      arms.observe(id, observation);
      controller.forward(genomes.row(id), observation, actions, scratch.data());
      arms.step(id, actions);
      EXPECT_EQ(arms.stop_step(id), arms.running(id) ? -1 : step);  // the arm counts its own steps
    }
    EXPECT_NEAR(arms.end_x(id), trajectory.number(row, "x"), kTolerance);
    EXPECT_NEAR(arms.end_y(id), trajectory.number(row, "y"), kTolerance);
    EXPECT_EQ(stop_reason_name(arms.stop_reason(id)), trajectory.text(row, "stop_reason"));
    ++checked;
  }
  EXPECT_EQ(checked, trajectory.rows.size());
  for (std::size_t id = 0; id < 4; ++id) EXPECT_FALSE(arms.running(id));
}

TEST(RedarmKinematics, StartSpiral) {
  Posture posture;
  forward_kinematics(start_angles().data(), posture);
  EXPECT_NEAR(posture.end_x(), 0.30647241083338184, 1e-15);
  EXPECT_NEAR(posture.end_y(), 0.6917421355612723, 1e-15);
  EXPECT_EQ(posture.x[0], kBaseX);
  EXPECT_EQ(posture.y[0], kBaseY);
  const auto angles = start_angles();
  EXPECT_NEAR(angles[0], M_PI / 5, 1e-15);
  EXPECT_EQ(angles[kJoints - 1], angles[0] / 4);
}

// A legal set of points to edit: a zig-zag in the free region x 0.3..0.335,
// y 0.45..0.95 (no two points within 0.0475 in L1).
Posture zigzag() {
  Posture p;
  for (int i = 0; i < kPoints; ++i) {
    p.x[i] = 0.3 + 0.035 * (i % 2);
    p.y[i] = 0.45 + 0.025 * i;
  }
  return p;
}

StopReason check(const Posture& p, double old_x, double old_y, double speed = 0) {
  return check_posture(p, old_x, old_y, speed);
}

TEST(RedarmKinematics, LegalityRulesInTheirOrder) {
  Posture p = zigzag();
  EXPECT_EQ(check(p, p.end_x(), p.end_y()), StopReason::none);
  // Speed: |dEE|/2 + v_19 > 1, with the signed last-joint speed.
  EXPECT_EQ(check(p, p.end_x() - 1.5, p.end_y()), StopReason::none);  // 0.75
  EXPECT_EQ(check(p, p.end_x() - 1.5, p.end_y(), 0.3), StopReason::speed);
  EXPECT_EQ(check(p, p.end_x() - 1.5, p.end_y(), -5.0), StopReason::none);
  // Arena: [0, 1) on both axes.
  Posture out = p;
  out.x[7] = 1.0;
  EXPECT_EQ(check(out, p.end_x(), p.end_y()), StopReason::arena);
  out.x[7] = -1e-17;
  EXPECT_EQ(check(out, p.end_x(), p.end_y()), StopReason::arena);
  out.x[7] = 0.0;
  out.y[7] = 0.0;
  EXPECT_EQ(check(out, p.end_x(), p.end_y()), StopReason::none);
  // Walls: strictly inside only.
  Posture wall = p;
  wall.x[20] = 0.5;
  wall.y[20] = 0.1;
  EXPECT_EQ(check(wall, wall.end_x(), wall.end_y()), StopReason::wall);
  wall.x[20] = .5 - .5 * 0.02;  // on the wall's left edge
  EXPECT_EQ(check(wall, wall.end_x(), wall.end_y()), StopReason::none);
  wall.x[20] = 0.9;
  wall.y[20] = 0.5;
  EXPECT_EQ(check(wall, wall.end_x(), wall.end_y()), StopReason::wall);
  // Self-collision: L1 distance below 0.0475 between any two points.
  Posture self = p;
  self.x[20] = self.x[0] - 0.02;
  self.y[20] = self.y[0] - 0.02;  // L1 0.04 from point 0
  EXPECT_EQ(check(self, self.end_x(), self.end_y()), StopReason::self);
  self.y[20] = self.y[0] - 0.0276;  // L1 0.0476
  EXPECT_EQ(check(self, self.end_x(), self.end_y()), StopReason::none);
  // The first failing rule names the stop.
  Posture both = self;
  both.y[20] = self.y[0] - 0.02;
  both.x[5] = 1.2;
  EXPECT_EQ(check(both, both.end_x(), both.end_y()), StopReason::arena);
}

TEST(RedarmKinematics, EveryPairOfPointsIsTestedForSelfCollision) {
  const Posture legal = zigzag();
  for (int a = 0; a < kPoints; ++a)
    for (int b = 0; b < kPoints; ++b) {
      if (b == a) continue;
      SCOPED_TRACE("points " + std::to_string(a) + " and " + std::to_string(b));
      Posture p = legal;
      // b just below and left of a, whichever comes first in the chain or in x.
      p.x[b] = p.x[a] - 0.02;
      p.y[b] = p.y[a] - 0.027;
      EXPECT_EQ(check(p, p.end_x(), p.end_y()), StopReason::self);
    }
}

TEST(RedarmKinematics, ObservationIsThatOfTheCurrentAngles) {
  // The batch keeps each arm's observation from its last posture: it must be
  // 2q - 1 of the angles it now has, bit for bit, after every legal step.
  ArmBatch arms(2);
  double actions[kJoints], observation[kJoints];
  int legal_steps = 0;
  for (int step = 0; step < 30; ++step) {
    for (int j = 0; j < kJoints; ++j) actions[j] = 0.8 * std::sin(0.7 * j + 0.3 * step);
    arms.step(1, actions);
    if (!arms.running(1)) break;
    ++legal_steps;
    for (std::size_t i = 0; i < arms.size(); ++i) {
      arms.observe(i, observation);
      for (int j = 0; j < kJoints; ++j) EXPECT_EQ(observation[j], joint_observation(arms.angles(i)[j]));
    }
  }
  EXPECT_GE(legal_steps, 5);
  EXPECT_NE(arms.angles(1)[0], arms.angles(0)[0]);  // arm 1 moved, arm 0 stayed at the start
}

TEST(RedarmEvaluator, OneAndTwoThreadsAreBitIdentical) {
  serene::testing::expect_same_outcomes_on_one_and_two_threads(
      serene::testing::normal_genomes(203, kNetwork.genome_size(), 11, 2.5), [](int threads) {
        RedarmSettings settings;
        settings.threads = threads;
        return std::make_unique<RedarmEvaluator>(settings);
      });
}

TEST(RedarmEvaluator, EpisodeStepsOverrideCutsTheEpisode) {
  const auto trajectory = read_golden("redarm_golden_traj.csv");
  const GenomeMatrix all = read_golden("redarm_golden.csv").genomes();
  RedarmSettings settings;
  settings.episode_steps = 10;
  RedarmEvaluator evaluator(settings);
  Evaluations out;
  evaluator.evaluate(all, out);
  for (std::size_t r = 0; r < out.size(); ++r) EXPECT_EQ(out.final_state[r], -1);  // all stop after 20
  for (std::size_t row = 0; row < trajectory.rows.size(); ++row) {
    if (trajectory.number(row, "step") != 10) continue;
    const std::size_t id = static_cast<std::size_t>(trajectory.number(row, "id"));
    EXPECT_NEAR(out.bd[2 * id], trajectory.number(row, "x"), kTolerance);
    EXPECT_NEAR(out.bd[2 * id + 1], trajectory.number(row, "y"), kTolerance);
  }
}

TEST(RedarmEvaluator, RejectsGenomesOfTheWrongSize) {
  RedarmEvaluator evaluator(RedarmSettings{});
  Evaluations out;
  EXPECT_THROW(evaluator.evaluate(GenomeMatrix(2, 10), out), std::invalid_argument);
  EXPECT_THROW(value_named(kRewardModes, "sometimes", "reward mode"), std::invalid_argument);
}

}  // namespace
}  // namespace serene::redarm

namespace serene::redarm {
namespace {

TEST(RedarmKinematics, EveryWallInteriorIsIllegal) {
  Posture p;
  for (int i = 0; i < kPoints; ++i) {
    p.x[i] = 0.3 + 0.035 * (i % 2);
    p.y[i] = 0.45 + 0.025 * i;
  }
  for (const Wall& wall : kWalls) {
    for (double fx : {0.1, 0.5, 0.9}) {
      for (double fy : {0.1, 0.5, 0.9}) {
        Posture q = p;
        q.x[20] = wall.x + fx * wall.w;
        q.y[20] = wall.y + fy * wall.h;
        EXPECT_EQ(check_posture(q, q.end_x(), q.end_y(), 0), StopReason::wall);
      }
    }
  }
}

}  // namespace
}  // namespace serene::redarm
