#include <gtest/gtest.h>

#include <vector>

#include "engine/random.hpp"
#include "support/golden_csv.hpp"
#include "tasks/curling/box2d_table.hpp"
#include "tasks/curling/curling_evaluator.hpp"

namespace serene::curling {
namespace {

using serene::testing::read_golden;

// Box2D 2.4.1 is the simulator the golden files came from, so every value is
// expected bit for bit (tests/data/README.md, "Curling": a 1-ulp motor change moves 181/400 balls).
TEST(CurlingBox2dGolden, FinalBallPositionsAndRewards) {
  const auto golden = read_golden("curling_golden.csv");
  CurlingSettings settings;
  settings.backend = Backend::box2d;
  settings.threads = 2;
  CurlingEvaluator evaluator(settings);
  Evaluations out;
  evaluator.evaluate(golden.genomes(), out);
  for (std::size_t r = 0; r < out.size(); ++r) {
    SCOPED_TRACE("genome id " + golden.text(r, "id"));
    EXPECT_EQ(out.bd[2 * r], static_cast<float>(golden.number(r, "x")));
    EXPECT_EQ(out.bd[2 * r + 1], static_cast<float>(golden.number(r, "y")));
    EXPECT_EQ(out.area[r], golden.number(r, "area"));
    EXPECT_DOUBLE_EQ(out.reward[r], golden.number(r, "reward"));
  }
}

TEST(CurlingBox2dGolden, ObservationsStepByStep) {
  const auto golden = read_golden("curling_golden.csv");
  const auto trajectory = read_golden("curling_golden_traj.csv");
  const GenomeMatrix genomes = golden.genomes();
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  std::vector<std::unique_ptr<Box2dTable>> tables;
  std::vector<int> steps_done(4, 0);
  std::vector<std::vector<double>> observations(4, std::vector<double>(kObservationSize));
  for (int id = 0; id < 4; ++id) {
    tables.push_back(std::make_unique<Box2dTable>());
    tables[id]->observe(observations[id].data());
  }
  const char* columns[kObservationSize] = {"ball_x", "ball_y", "angle0", "angle1", "speed0", "speed1"};
  double actions[2];
  for (std::size_t row = 0; row < trajectory.rows.size(); ++row) {
    const int id = static_cast<int>(trajectory.number(row, "id"));
    const int step = static_cast<int>(trajectory.number(row, "step"));
    for (; steps_done[id] < step; ++steps_done[id]) {
      controller.forward(genomes.row(id), observations[id].data(), actions, scratch.data());
      tables[id]->step(actions);
      tables[id]->observe(observations[id].data());
    }
    SCOPED_TRACE("id " + std::to_string(id) + " step " + std::to_string(step));
    for (int k = 0; k < kObservationSize; ++k)
      ASSERT_EQ(observations[id][k], static_cast<float>(trajectory.number(row, columns[k]))) << columns[k];
  }
}

TEST(CurlingBox2d, AReusedWorldGivesTheSameEpisodes) {
  // Each tile reuses one world across its episodes and across batches: the
  // same genome must give the same ball wherever it falls in a batch.
  Random random(21);
  GenomeMatrix genomes(9, kNetwork.genome_size());
  for (std::size_t g = 0; g < genomes.rows() * genomes.genome_size(); ++g) genomes.data()[g] = 2 * random.normal();
  for (std::size_t g = 0; g < genomes.genome_size(); ++g) genomes.row(8)[g] = genomes.row(1)[g];
  CurlingSettings settings;
  settings.backend = Backend::box2d;
  settings.episode_steps = 200;
  CurlingEvaluator evaluator(settings);
  Evaluations first, second;
  evaluator.evaluate(genomes, first);
  evaluator.evaluate(genomes, second);
  EXPECT_EQ(first.bd, second.bd);
  EXPECT_EQ(first.bd[2], first.bd[16]);
  EXPECT_EQ(first.bd[3], first.bd[17]);
  settings.threads = 2;
  Evaluations threaded;
  CurlingEvaluator(settings).evaluate(genomes, threaded);
  EXPECT_EQ(first.bd, threaded.bd);
}

TEST(CurlingSpec, MotorSpeedIsTheClippedAction) {
  EXPECT_EQ(motor_speed(0.25), 0.25f);
  EXPECT_EQ(motor_speed(-0.25), -0.25f);
  EXPECT_EQ(motor_speed(3.0), 1.0f);
  EXPECT_EQ(motor_speed(-7.0), -1.0f);
  EXPECT_EQ(motor_speed(0.0), 0.0f);
  EXPECT_EQ(kJoint1Limit, 2.8274335861206055f);  // the float b2_pi, not 3.14159265359
  EXPECT_EQ(kJoint0Limit, 1.2566370964050293f);
  EXPECT_EQ(kLink1CentreY, 1.39999998f);
}

TEST(CurlingBox2d, StartsAtRestWithTheBallAtTableMinusHalfPointTwo) {
  Box2dTable table;
  double observation[kObservationSize];
  table.observe(observation);
  EXPECT_EQ(std::vector<double>(observation, observation + kObservationSize),
            (std::vector<double>{-0.5, static_cast<float>(0.200000048), 0, 0, 0, 0}));
}

}  // namespace
}  // namespace serene::curling
