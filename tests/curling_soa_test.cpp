#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/genome_ops.hpp"
#include "engine/network.hpp"
#include "engine/random.hpp"
#include "support/golden_csv.hpp"
#include "tasks/curling/box2d_table.hpp"
#include "tasks/curling/curling_evaluator.hpp"
#include "tasks/curling/outcome_statistics.hpp"
#include "tasks/curling/soa_tables.hpp"

namespace serene::curling {
namespace {

using serene::testing::read_golden;

constexpr double kStill[2] = {0.0, 0.0};
const double kDamping = 1.0 / (1.0 + static_cast<double>(kTimeStep) * kBallLinearDamping);

// The ball alone at a table-frame position and velocity, the arm at rest upright.
SoaTables table_with_ball(double x, double y, double vx, double vy) {
  SoaTables table(1);
  SoaTableState state;
  state.ball_x = x + kTableCentre;
  state.ball_y = y + kTableCentre;
  state.ball_vx = vx;
  state.ball_vy = vy;
  table.set_state(0, state);
  return table;
}

struct Bounce {
  double before[3], after[3];  // ball [vx, vy, spin] the step before and the step of the bounce
  double x_after;
};

// Steps both backends until the ball's vx changes sign (or `steps` pass).
template <class Step, class Read>
Bounce first_bounce(Step step, Read read, int steps) {
  Bounce b{};
  read(b.before);
  for (int t = 0; t < steps; ++t) {
    step();
    double v[3];
    read(v);
    if (v[0] * b.before[0] <= 0 && b.before[0] != 0) {
      std::copy(v, v + 3, b.after);
      return b;
    }
    std::copy(v, v + 3, b.before);
  }
  return b;
}

Bounce soa_bounce(double vx, double vy) {
  SoaTables table = table_with_ball(-1.0, -0.8, vx, vy);
  Bounce b = first_bounce([&] { table.step(0, kStill); },
                          [&](double* v) {
                            const SoaTableState s = table.state(0);
                            v[0] = s.ball_vx, v[1] = s.ball_vy, v[2] = s.ball_spin;
                          },
                          200);
  b.x_after = table.state(0).ball_x - kTableCentre;
  return b;
}

Bounce box2d_bounce(double vx, double vy) {
  Box2dTable table;
  table.place_ball(-1.0, -0.8, vx, vy);
  Bounce b = first_bounce([&] { table.step(kStill); }, [&](double* v) { table.ball_velocity(v); }, 200);
  double observation[kObservationSize];
  table.observe(observation);
  b.x_after = observation[0];
  return b;
}

// Ball at 2 m/s into the left wall: above Box2D's 1 m/s threshold, so it
// leaves at restitution 0.9 of its speed after that step's damping. The
// time-of-impact step solves exactly this, so the analytic value holds to
// rounding; Box2D (float) agrees to 1e-4 relative (measured: 5 digits).
TEST(CurlingSoaContact, BallIntoAWallAboveTheThresholdBouncesWithRestitution) {
  const Bounce soa = soa_bounce(-2.0, 0.0), box2d = box2d_bounce(-2.0, 0.0);
  ASSERT_LT(soa.before[0], 0);
  EXPECT_NEAR(soa.after[0], kBallRestitution * kDamping * -soa.before[0], 1e-9);
  EXPECT_NEAR(soa.after[1], 0.0, 1e-12);
  EXPECT_NEAR(soa.after[0], box2d.after[0], 1e-4 * box2d.after[0]);
  EXPECT_GT(soa.x_after, -1.30);  // never past one slop into the wall
}

// Ball at 0.5 m/s: below the threshold, it stops against the wall without
// bouncing. It arrives at about 0.25 m/s, sinks less than the one slop
// Box2D's position correction tolerates, and rests there as in Box2D: centre
// between 1.5 - 0.05 (wall) - 0.01 (skin) - 0.15 (radius) = 1.29 and one slop deeper.
TEST(CurlingSoaContact, BallIntoAWallBelowTheThresholdStopsAgainstIt) {
  SoaTables soa = table_with_ball(-1.0, -0.8, -0.5, 0.0);
  Box2dTable box2d;
  box2d.place_ball(-1.0, -0.8, -0.5, 0.0);
  for (int t = 0; t < 240; ++t) {
    soa.step(0, kStill);
    box2d.step(kStill);
  }
  double observation[kObservationSize], velocity[3];
  box2d.observe(observation);
  box2d.ball_velocity(velocity);
  const SoaTableState s = soa.state(0);
  const double x = s.ball_x - kTableCentre;
  EXPECT_NEAR(s.ball_vx, 0.0, 1e-6);
  EXPECT_NEAR(velocity[0], 0.0, 1e-6);
  EXPECT_LE(x, -1.29);
  EXPECT_GE(x, -1.295);
  EXPECT_NEAR(x, observation[0], 1e-4);  // measured: equal to 6 digits
}

// An oblique hit (vx = -2, vy = 1): friction 0.9 x 0.2 mixed to 0.42 is more
// than enough to make the disc roll at once. Rolling about the contact point
// (Box2D's, midway into the overlap, a lever arm r between R - 1.5 slop and
// R) takes vy * 1 / (1 + 2 r^2 / R^2) of the tangential speed (I = m R^2 / 2):
// vy' is between 0.64 and 0.67 of vy. Box2D agrees within 0.1 % (measured:
// velocity and spin equal to 5 digits).
TEST(CurlingSoaContact, AnObliqueBounceRollsAlongTheWall) {
  const Bounce soa = soa_bounce(-2.0, 1.0), box2d = box2d_bounce(-2.0, 1.0);
  const double vy_before = soa.before[1] * kDamping;
  const double low_r = 1.0 - 1.5 * 0.005 / kBallRadius;
  EXPECT_GE(soa.after[1], vy_before * (1.0 - 1.0 / (1.0 + 2.0 * low_r * low_r)) - 1e-9);
  EXPECT_LE(soa.after[1], vy_before * 2.0 / 3.0 + 1e-9);
  EXPECT_NEAR(soa.after[0], kBallRestitution * kDamping * -soa.before[0], 1e-9);
  EXPECT_NEAR(soa.after[1], box2d.after[1], 1e-3 * box2d.after[1]);
  EXPECT_NEAR(soa.after[2], box2d.after[2], 1e-3 * std::abs(box2d.after[2]));
}

// The ball at rest struck by the arm from the start position: link 1 alone
// at 1 rad/s (a contact below the restitution threshold, then pushing), and
// both joints at 1 rad/s (about 4.7 m/s out, with restitution). Box2D's
// outgoing velocity over the first three steps of motion is matched within
// 0.5 % of the speed (measured at most 0.09 % and 0.07 %; 0.9 % and 0.7 %
// when the contact solve stopped at 20 sweeps unconverged).
TEST(CurlingSoaContact, ABallStruckByTheArmLeavesAsInBox2d) {
  for (double joint0 : {0.0, 1.0}) {
    SCOPED_TRACE("joint 0 at " + std::to_string(joint0));
    const double actions[2] = {joint0, 1.0};
    SoaTables soa(1);
    Box2dTable box2d;
    int moving = 0;
    for (int t = 0; t < 40 && moving < 3; ++t) {
      soa.step(0, actions);
      box2d.step(actions);
      double v[3];
      box2d.ball_velocity(v);
      const SoaTableState s = soa.state(0);
      if (v[0] == 0 && s.ball_vx == 0) continue;
      const double speed = std::hypot(v[0], v[1]);
      const double tolerance = 0.005 * speed;
      EXPECT_NEAR(s.ball_vx, v[0], tolerance) << "step " << t;
      EXPECT_NEAR(s.ball_vy, v[1], tolerance) << "step " << t;
      ++moving;
    }
    EXPECT_EQ(moving, 3);
  }
}

// Continuous collision: at 100 m/s the ball would cross the table in a step;
// it must still bounce off the wall. A 30 m/s ball thrown at link 1 (core
// 0.1 wide, at table x = 0) must never get its centre past the link's near
// face, and end up thrown back.
TEST(CurlingSoaContact, AFastBallNeverTunnels) {
  SoaTables wall = table_with_ball(-1.0, -0.8, -100.0, 0.0);
  for (int t = 0; t < 3; ++t) {
    wall.step(0, kStill);
    EXPECT_GT(wall.state(0).ball_x - kTableCentre, -1.30) << "step " << t;
  }
  EXPECT_GT(wall.state(0).ball_vx, 0);
  SoaTables link = table_with_ball(-0.6, -0.1, 30.0, 0.0);
  for (int t = 0; t < 5; ++t) {
    link.step(0, kStill);
    EXPECT_LT(link.state(0).ball_x - kTableCentre, -kLinkHalfWidth) << "step " << t;
  }
  EXPECT_LT(link.state(0).ball_vx, 0);
}

// Joint limits hold like Box2D 2.4's speculative ones: never crossed, and
// reached, the speed then reading (limit - q) / dt, i.e. about 0. Folding
// link 1 back keeps the arm off the walls on the way.
TEST(CurlingSoaJoints, LimitsHoldAndAreReached) {
  for (double direction : {1.0, -1.0}) {
    const double actions[2] = {direction, -direction};
    SoaTables table(1);
    for (int t = 0; t < 300; ++t) {
      table.step(0, actions);
      const SoaTableState s = table.state(0);
      ASSERT_LE(std::abs(s.angle[0]), kJoint0Limit + 1e-9) << "step " << t;
      ASSERT_LE(std::abs(s.angle[1]), kJoint1Limit + 1e-9) << "step " << t;
    }
    const SoaTableState s = table.state(0);
    EXPECT_NEAR(s.angle[0], direction * kJoint0Limit, 1e-6);
    EXPECT_NEAR(s.angle[1], -direction * kJoint1Limit, 1e-6);
    EXPECT_NEAR(s.speed[0], 0.0, 1e-6);
    EXPECT_NEAR(s.speed[1], 0.0, 1e-6);
  }
}

bool same_state(const SoaTableState& a, const SoaTableState& b) {
  return a.angle[0] == b.angle[0] && a.angle[1] == b.angle[1] && a.speed[0] == b.speed[0] &&
         a.speed[1] == b.speed[1] && a.ball_x == b.ball_x && a.ball_y == b.ball_y && a.ball_vx == b.ball_vx &&
         a.ball_vy == b.ball_vy && a.ball_spin == b.ball_spin;
}

TEST(CurlingSoaJoints, AnArmSettledAtItsLimitsMovesAgainWhenItsMotorsChange) {
  // Both joints driven into their limits, the ball untouched: within 200
  // steps the table stops changing (it is settled, its steps skipped).
  const double into_limits[2] = {-1.0, 1.0}, away[2] = {1.0, -1.0};
  SoaTables table(1);
  for (int t = 0; t < 200; ++t) table.step(0, into_limits);
  const SoaTableState held = table.state(0);
  EXPECT_NEAR(held.angle[0], -kJoint0Limit, 1e-6);
  EXPECT_NEAR(held.angle[1], kJoint1Limit, 1e-6);
  for (int t = 0; t < 50; ++t) {
    table.step(0, into_limits);
    ASSERT_TRUE(same_state(table.state(0), held)) << "step " << t;
  }
  // New motor speeds wake it: the joints leave their limits at once.
  table.step(0, away);
  const SoaTableState moved = table.state(0);
  EXPECT_GT(moved.speed[0], 0.5);
  EXPECT_LT(moved.speed[1], -0.5);
  EXPECT_GT(moved.angle[0], held.angle[0]);
  EXPECT_LT(moved.angle[1], held.angle[1]);
}

// Joint 0 held at its lower limit by its motor while joint 1 swings link 1
// into the right wall at its motor speed. Until the tip touches, nothing
// may slow joint 1: not the held motor's warm start when the solver takes
// over from the joints' closed form, nor the wall rows of the corners as
// they come within reach. At the first step off that speed the tip is at the
// wall, and it never sinks deeper than the one slop the rows allow (a
// corner that slipped past them would be 1.7 slops deep here, after the
// position correction).
TEST(CurlingSoaJoints, ALinkSwingingIntoAWallKeepsItsMotorSpeedUntilItTouches) {
  SoaTableState start;
  start.angle[0] = -kJoint0Limit;
  start.angle[1] = kJoint0Limit;  // link 1 upright
  start.ball_x = kBallStartX;
  start.ball_y = kBallStartY;
  SoaTables table(1);
  table.set_state(0, start);
  const double actions[2] = {-1.0, -1.0};
  const double wall_face = kTableSize - kWallHalfThickness, skins = 2 * 0.01, slop = 0.005;
  int touched = -1;  // the first step off the motor speed
  for (int t = 0; t < 60; ++t) {
    table.step(0, actions);
    const SoaTableState s = table.state(0);
    // Link 1's outer corners, from joint 1 along the link and across it.
    const double q = s.angle[0], theta = s.angle[0] + s.angle[1];
    const double joint_x = kTableCentre - std::sin(q), tip_x = joint_x - 0.9 * std::sin(theta);
    const double gap = wall_face - (tip_x + kLinkHalfWidth * std::abs(std::cos(theta))) - skins;
    ASSERT_GT(gap, -1.1 * slop) << "step " << t;
    if (touched >= 0) continue;
    ASSERT_NEAR(s.speed[0], 0.0, 1e-9) << "step " << t;
    if (std::abs(s.speed[1] + 1.0) > 1e-9) {
      touched = t;
      EXPECT_LT(gap, 0.001) << "step " << t;
    }
  }
  EXPECT_GT(touched, 20) << "link 1 never reached the wall, or left its motor speed at once";
}

GenomeMatrix random_genomes(std::size_t count, unsigned seed) {
  Random random(seed);
  GenomeMatrix genomes(count, kNetwork.genome_size());
  for (std::size_t i = 0; i < count; ++i) sample_genome(random, genomes.row(i), genomes.genome_size());
  return genomes;
}

TEST(CurlingSoa, BitIdenticalOnOneAndTwoThreadsAndAnywhereInTheBatch) {
  GenomeMatrix genomes = random_genomes(21, 5);
  for (std::size_t g = 0; g < genomes.genome_size(); ++g) genomes.row(20)[g] = genomes.row(3)[g];
  CurlingSettings settings;
  settings.episode_steps = 300;
  Evaluations one, two, again;
  CurlingEvaluator evaluator(settings);
  evaluator.evaluate(genomes, one);
  evaluator.evaluate(genomes, again);
  settings.threads = 2;
  CurlingEvaluator(settings).evaluate(genomes, two);
  EXPECT_EQ(one.bd, two.bd);
  EXPECT_EQ(one.bd, again.bd);
  EXPECT_EQ(one.bd[6], one.bd[40]);
  EXPECT_EQ(one.bd[7], one.bd[41]);
}

// A settled table leaves the evaluator's batch, controller included. Each
// genome run alone, its controller called on every step, must end where the
// evaluator put it; the sample has tables settling mid-episode while the rest
// of their tile moves on.
TEST(CurlingSoa, SettledTablesLeaveTheBatchWithTheSameResults) {
  const GenomeMatrix genomes = random_genomes(40, 11);
  CurlingSettings settings;
  Evaluations evaluated;
  CurlingEvaluator(settings).evaluate(genomes, evaluated);
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  int settled_early = 0;
  for (std::size_t g = 0; g < genomes.rows(); ++g) {
    SoaTables table(1);
    double observation[kObservationSize], actions[kActionSize];
    table.observe(0, observation);
    int settled_at = -1;
    for (int step = 0; step < settings.episode_steps; ++step) {
      controller.forward(genomes.row(g), observation, actions, scratch.data());
      table.step(0, actions);
      table.observe(0, observation);
      if (settled_at < 0 && table.settled(0)) settled_at = step;
    }
    settled_early += settled_at >= 0 && settled_at < settings.episode_steps - 100;
    EXPECT_EQ(observation[0], evaluated.bd[2 * g]) << "genome " << g;
    EXPECT_EQ(observation[1], evaluated.bd[2 * g + 1]) << "genome " << g;
  }
  EXPECT_GE(settled_early, 3);
}

struct BothBackends {
  Evaluations box2d, soa;
  ProblemInfo problem;
};

BothBackends evaluate_on_both(const GenomeMatrix& genomes) {
  BothBackends both;
  CurlingSettings settings;
  settings.threads = 2;
  settings.backend = Backend::box2d;
  CurlingEvaluator box2d(settings);
  box2d.evaluate(genomes, both.box2d);
  settings.backend = Backend::soa;
  CurlingEvaluator soa(settings);
  soa.evaluate(genomes, both.soa);
  both.problem = soa.problem();
  return both;
}

// The golden genomes: the same ones are rewarded, the same balls are never
// touched (the arm's free motion agrees to rounding), and coverage agrees
// within two cells (Box2D's balls fill 16, SoA's 18). 14 of the 32 balls end
// in another cell than Box2D's, so a solver change within its tolerance moves
// the count by a cell or two.
TEST(CurlingSoaDistribution, GoldenGenomesAgreeWithBox2d) {
  const BothBackends both = evaluate_on_both(read_golden("curling_golden.csv").genomes());
  const OutcomeStatistics box2d = outcome_statistics(both.box2d, both.problem);
  const OutcomeStatistics soa = outcome_statistics(both.soa, both.problem);
  for (std::size_t a = 0; a < box2d.rewarded_share.size(); ++a)
    EXPECT_EQ(soa.rewarded_share[a], box2d.rewarded_share[a]) << "area " << a;
  EXPECT_EQ(soa.untouched_share, box2d.untouched_share);
  EXPECT_NEAR(soa.coverage, box2d.coverage, 2.0 / 2500 + 1e-12);
}

// 300 random N(0, 1) genomes (the in-test sample; 2000 in the study of docs/tasks/curling.md).
// Both backends see the same genomes, so the differences are paired and far
// smaller than a share's sampling error (0.03 at n = 300). Measured: equal
// rewarded and untouched shares, coverage 0.023 against Box2D's 0.022, 0.407
// against a wall on both. Bounds: shares within 0.01, coverage within 0.005
// (12 of the 2500 cells), balls against a wall within 0.03.
TEST(CurlingSoaDistribution, RandomGenomesAgreeWithBox2d) {
  const BothBackends both = evaluate_on_both(random_genomes(300, 2021));
  const OutcomeStatistics box2d = outcome_statistics(both.box2d, both.problem);
  const OutcomeStatistics soa = outcome_statistics(both.soa, both.problem);
  for (std::size_t a = 0; a < box2d.rewarded_share.size(); ++a)
    EXPECT_NEAR(soa.rewarded_share[a], box2d.rewarded_share[a], 0.01) << "area " << a;
  EXPECT_NEAR(soa.untouched_share, box2d.untouched_share, 0.01);
  EXPECT_NEAR(soa.coverage, box2d.coverage, 0.005);
  EXPECT_NEAR(soa.wall_share, box2d.wall_share, 0.03);
}

TEST(CurlingSoa, BackendNames) {
  EXPECT_EQ(value_named(kBackends, "soa", "backend"), Backend::soa);
  EXPECT_EQ(value_named(kBackends, "box2d", "backend"), Backend::box2d);
  EXPECT_THROW(value_named(kBackends, "bullet", "backend"), std::invalid_argument);
  EXPECT_EQ(CurlingSettings{}.backend, Backend::soa);  // the default
}

}  // namespace
}  // namespace serene::curling
