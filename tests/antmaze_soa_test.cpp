// The ant maze's SoA backend (docs/tasks/antmaze.md, "The SoA backend")
// against MuJoCo 2.2.2 on the same model: its kernels on random states, short
// horizons step by step and the golden runs' first control steps; then the
// invariants of its mechanics (momentum and energy in free flight, limits),
// what it refuses and how a diverging ant ends.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <unistd.h>

#include "support/golden_csv.hpp"
#include "support/thread_identity.hpp"
#include "tasks/antmaze/antmaze_evaluator.hpp"
#include "tasks/antmaze/soa_ant_batch.hpp"
#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {
namespace {

const AntModel& shipped() {
  static const AntModel model(default_model_path());
  return model;
}

struct MujocoData {
  explicit MujocoData(const mjModel* m) : data(mj_makeData(m), mj_deleteData) {}
  std::unique_ptr<mjData, void (*)(mjData*)> data;
};

// A random state: the torso anywhere from lying to standing, with random
// joint angles (past their limits too) and velocities; every third one
// against the inner west wall's east face (x = -14.7).
struct RandomState {
  double qpos[kPositions], qvel[kDofs], ctrl[8];
};
RandomState random_state(std::mt19937_64& rng, int trial) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0, 1);
  RandomState s;
  for (int k = 0; k < kPositions; ++k) s.qpos[k] = shipped().compiled()->qpos0[k];
  s.qpos[0] += 3 * normal(rng);
  s.qpos[1] += 3 * normal(rng);
  s.qpos[2] = 0.25 + 0.4 * std::fabs(normal(rng));
  for (int k = 3; k < 7; ++k) s.qpos[k] += 0.3 * normal(rng);
  for (int k = 7; k < kPositions; ++k) s.qpos[k] = 0.8 * normal(rng);
  for (double& v : s.qvel) v = normal(rng);
  for (double& c : s.ctrl) c = 1.2 * normal(rng);
  if (trial % 3 == 0) {
    s.qpos[0] = -14.7 + 0.35 + 0.5 * uniform(rng);
    s.qpos[1] = 10;
  }
  return s;
}

TEST(SoaAnt, DynamicsMatchMujocoOnRandomStates) {
  const mjModel* m = shipped().compiled();
  const SoaAntModel model(*m);
  const AntTree tree(model);
  MujocoData mujoco(m);
  mjData* d = mujoco.data.get();
  std::mt19937_64 rng(11);
  ForwardScratch scratch;
  int with_wall_contacts = 0, with_limits = 0;
  for (int trial = 0; trial < 120; ++trial) {
    SCOPED_TRACE(trial);
    RandomState s = random_state(rng, trial);
    mj_resetData(m, d);
    std::copy_n(s.qpos, kPositions, d->qpos);
    std::copy_n(s.qvel, kDofs, d->qvel);
    std::copy_n(s.ctrl, 8, d->ctrl);
    mj_forward(m, d);
    double warm[kDofs] = {0}, qacc[kDofs], qacc_smooth[kDofs];
    ASSERT_TRUE(forward(model, tree, s.qpos, s.qvel, s.ctrl, warm, qacc, scratch));
    smooth_acceleration(tree, scratch.lanes, 0, qacc_smooth);
    double full_mass[kDofs * kDofs];
    mj_fullM(m, full_mass, d->qM);
    for (int k = 0; k < kDofs * kDofs; ++k) ASSERT_NEAR(scratch.lanes.mass[k][0], full_mass[k], 1e-12) << k;
    for (int k = 0; k < kDofs; ++k) {
      ASSERT_NEAR(qacc_smooth[k], d->qacc_smooth[k], 1e-10 * (1 + std::fabs(d->qacc_smooth[k]))) << k;
      ASSERT_NEAR(qacc[k], d->qacc[k], 1e-7 * (1 + std::fabs(d->qacc[k]))) << k;
    }
    int contacts = 0;
    for (int c = 0; c < d->ncon; ++c) {
      contacts += !d->contact[c].exclude;
      with_wall_contacts += !d->contact[c].exclude && m->geom_type[d->contact[c].geom2] == mjGEOM_BOX;
    }
    ASSERT_EQ(static_cast<int>(scratch.contacts.size()), contacts);
    ASSERT_EQ(scratch.rows[0].count, d->nefc);
    for (int r = 0; r < d->nefc; ++r) with_limits += d->efc_type[r] == mjCNSTR_LIMIT_JOINT;
  }
  // The states exercise what they are meant to.
  EXPECT_GT(with_wall_contacts, 40);
  EXPECT_GT(with_limits, 200);
}

TEST(SoaAnt, FiftyControlStepsFollowMjStep) {
  const mjModel* m = shipped().compiled();
  const SoaAntModel model(*m);
  const AntTree tree(model);
  MujocoData mujoco(m);
  mjData* d = mujoco.data.get();
  mj_resetData(m, d);
  double qpos[kPositions], qvel[kDofs] = {0}, warm[kDofs] = {0};
  std::copy_n(m->qpos0, kPositions, qpos);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> control(-1, 1);
  ForwardScratch scratch;
  for (int step = 0; step < 50; ++step) {
    double ctrl[8];
    for (double& c : ctrl) c = control(rng);
    std::copy_n(ctrl, 8, d->ctrl);
    for (int k = 0; k < kFrameSkip; ++k) {
      mj_step(m, d);
      ASSERT_TRUE(rk4_step(model, tree, qpos, qvel, ctrl, warm, scratch));
    }
    for (int k = 0; k < kPositions; ++k) ASSERT_NEAR(qpos[k], d->qpos[k], 1e-9) << "step " << step << " qpos " << k;
    for (int k = 0; k < kDofs; ++k) ASSERT_NEAR(qvel[k], d->qvel[k], 1e-7) << "step " << step << " qvel " << k;
  }
  EXPECT_LT(d->qpos[2], 0.5);  // it fell onto the floor: the contacts took part
}

// The golden runs (the original MuJoCo setup) over their first ten control
// steps, where any faithful model agrees to ~1e-12 before the chaos sets in.
TEST(SoaAnt, TheGoldenGenomesFirstTenControlSteps) {
  const auto golden = serene::testing::read_golden("antmaze_golden.csv");
  const auto trajectory = serene::testing::read_golden("antmaze_golden_traj.csv");
  const GenomeMatrix genomes = golden.genomes();
  auto model = std::make_shared<const SoaAntModel>(*shipped().compiled());
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  double observation[kObservationSize], actions[kMotors];
  int checked = 0;
  for (std::size_t r = 0; r < golden.rows.size(); ++r) {
    if (golden.number(r, "steps") != 300) continue;
    const double id = golden.number(r, "id");
    SoaAntBatch ant(model, 1, nullptr, kFrameSkip);
    for (int step = 1; step <= 10; ++step) {
      ant.observe(0, observation);
      controller.forward(genomes.row(r), observation, actions, scratch.data());
      ant.step(0, actions);
      for (std::size_t t = 0; t < trajectory.rows.size(); ++t) {
        if (trajectory.number(t, "id") != id || trajectory.number(t, "step") != step) continue;
        SCOPED_TRACE("id " + std::to_string(id) + " step " + std::to_string(step));
        EXPECT_NEAR(ant.torso_x(0), trajectory.number(t, "x"), 1e-9);
        EXPECT_NEAR(ant.torso_y(0), trajectory.number(t, "y"), 1e-9);
        EXPECT_NEAR(ant.qpos(0)[2], trajectory.number(t, "z"), 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 280);
}

// Linear and angular momentum (about the centre of mass) and the kinetic
// energy 1/2 qvel' M qvel of the ant in state (qpos, qvel).
struct Motion {
  Vec3 linear{}, angular{};
  double energy = 0;
};
Motion motion_of(const SoaAntModel& model, const AntTree& tree, double* qpos, const double* qvel) {
  DynamicsLanes lanes;
  const double ctrl[8] = {0};
  double* const positions[1] = {qpos};
  const double* const velocities[1] = {qvel};
  const double* const controls[1] = {ctrl};
  compute_dynamics(model, tree, 1, positions, velocities, controls, lanes);
  // Lane 0 is the ant.
  const auto vec3 = [](const DynamicsLanes::L3& v) { return Vec3{v[0][0], v[1][0], v[2][0]}; };
  const Vec3 point = vec3(lanes.point);
  double mass = 0;
  Vec3 centre{};
  for (int b = 0; b < tree.bodies; ++b) {
    mass += model.bodies[b].mass;
    centre = add(centre, scale(vec3(lanes.com[b]), model.bodies[b].mass));
  }
  centre = scale(centre, 1 / mass);
  Motion motion;
  for (int b = 0; b < tree.bodies; ++b) {
    const AntBody& body = model.bodies[b];
    const auto& v = lanes.velocity[b];
    const Vec3 w = {v[0][0], v[1][0], v[2][0]};
    const Vec3 com = vec3(lanes.com[b]);
    const Vec3 com_velocity = add(Vec3{v[3][0], v[4][0], v[5][0]}, cross(w, sub(com, point)));
    motion.linear = add(motion.linear, scale(com_velocity, body.mass));
    // r x m v plus the body's own spin I w, I = R I_body R'.
    Mat3 r;
    for (int k = 0; k < 9; ++k) r[k] = lanes.xrot[b][k][0];
    const auto& i = body.inertia;
    const Vec3 local_w = rotate_back(r, w);
    const Vec3 spin = rotate(r, {i[0] * local_w[0] + i[3] * local_w[1] + i[4] * local_w[2],
                                 i[3] * local_w[0] + i[1] * local_w[1] + i[5] * local_w[2],
                                 i[4] * local_w[0] + i[5] * local_w[1] + i[2] * local_w[2]});
    motion.angular = add(motion.angular, add(cross(sub(com, centre), scale(com_velocity, body.mass)), spin));
  }
  DofMatrix m;
  for (int k = 0; k < kDofs * kDofs; ++k) m[k] = lanes.mass[k][0];
  double mv[kDofs];
  tree_multiply(tree, m, qvel, mv);
  for (int k = 0; k < kDofs; ++k) motion.energy += 0.5 * qvel[k] * mv[k];  // the rotors' armature included
  return motion;
}

// How far momentum and energy drift (relative, the worst of the three) over
// 1 s of free flight: no gravity, no damping, no motor force, far above the
// floor, so nothing acts on the ant; or, with gravity, how far the linear
// momentum is from its own m g t. RK4 does not conserve them exactly, but the
// mechanics do: the drift falls with the step, as h^2 (MuJoCo's RK4 moves the
// free joint's quaternion by a weighted sum of the stages' body-frame angular
// velocities, a second-order rule for the rotation; ours is the same).
double free_flight_drift(double timestep, bool gravity) {
  SoaAntModel model(*shipped().compiled());
  model.timestep = timestep;
  if (!gravity) model.gravity = {0, 0, 0};
  model.damping.fill(0);
  const AntTree tree(model);
  double qpos[kPositions], qvel[kDofs], warm[kDofs] = {0};
  std::copy_n(model.qpos0.data(), kPositions, qpos);
  qpos[2] = 20;
  for (const HingeLimit& limit : model.limits) qpos[limit.qpos] = 0.5 * (limit.lower + limit.upper);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0, 0.3);
  for (double& v : qvel) v = normal(rng);
  for (int k = 6; k < kDofs; ++k) qvel[k] = 0.05 * normal(rng);  // slow enough to stay inside the limits
  const Motion before = motion_of(model, tree, qpos, qvel);
  ForwardScratch scratch;
  const double ctrl[8] = {0};
  const int steps = static_cast<int>(std::lround(1.0 / timestep));
  for (int step = 0; step < steps; ++step) {
    EXPECT_TRUE(rk4_step(model, tree, qpos, qvel, ctrl, warm, scratch));
    EXPECT_EQ(scratch.rows[0].count, 0);  // no contact, no limit
  }
  const Motion after = motion_of(model, tree, qpos, qvel);
  double mass = 0;
  for (const AntBody& body : model.bodies) mass += body.mass;
  const Vec3 expected = add(before.linear, scale(model.gravity, mass * steps * timestep));
  double drift = norm(sub(after.linear, expected)) / norm(before.linear);
  if (!gravity) {
    drift = std::max(drift, norm(sub(after.angular, before.angular)) / norm(before.angular));
    drift = std::max(drift, std::fabs(after.energy - before.energy) / before.energy);
  }
  return drift;
}

TEST(SoaAnt, FreeFlightConservesMomentumAndEnergy) {
  const double coarse = free_flight_drift(0.005, false), fine = free_flight_drift(0.0025, false);
  EXPECT_LT(coarse, 1e-7);
  EXPECT_LT(fine, coarse / 3);  // second order: 1/4
}

TEST(SoaAnt, GravityAcceleratesTheMomentumAsAWhole) {
  const double coarse = free_flight_drift(0.005, true), fine = free_flight_drift(0.0025, true);
  EXPECT_LT(coarse, 1e-7);
  EXPECT_LT(fine, coarse / 3);
}

TEST(SoaAnt, JointLimitsHoldAgainstFullTorque) {
  auto model = std::make_shared<const SoaAntModel>(*shipped().compiled());
  SoaAntBatch ant(model, 2, nullptr, kFrameSkip);
  const double up[8] = {1, 1, 1, 1, 1, 1, 1, 1}, down[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  for (int step = 0; step < 200; ++step) {
    ant.step(0, up);
    ant.step(1, down);
  }
  int at_a_limit = 0;
  for (std::size_t i = 0; i < 2; ++i)
    for (const HingeLimit& limit : model->limits) {
      const double q = ant.qpos(i)[limit.qpos];
      EXPECT_GT(q, limit.lower - 0.05) << i << " " << limit.qpos;  // soft limits give a little
      EXPECT_LT(q, limit.upper + 0.05) << i << " " << limit.qpos;
      at_a_limit += std::fabs(q - limit.lower) < 0.05 || std::fabs(q - limit.upper) < 0.05;
    }
  EXPECT_GE(at_a_limit, 8);
}

std::string model_error(const std::string& xml_edit_from, const std::string& xml_edit_to) {
  std::ifstream in(default_model_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::size_t at = xml.find(xml_edit_from);
  if (at == std::string::npos) return "edit not found: " + xml_edit_from;
  xml.replace(at, xml_edit_from.size(), xml_edit_to);
  const auto path = std::filesystem::temp_directory_path() / ("serene_soa_edit_" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << xml;
  std::string error = "accepted";
  try {
    const AntModel model(path.string());
    const SoaAntModel soa(*model.compiled());
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  std::filesystem::remove(path);
  return error;
}

TEST(SoaAnt, RefusesWhatItDoesNotSimulateInOneLine) {
  const auto refuses = [](const std::string& error, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_NE(error.find("the SoA ant backend does not simulate " + what), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  };
  refuses(model_error("integrator=\"RK4\"", "integrator=\"Euler\""), "an integrator other than RK4");
  refuses(model_error("gravity=\"0 0 -9.81\"", "gravity=\"0 0 -9.81\" cone=\"elliptic\""),
          "elliptic friction cones");
  refuses(model_error("<pair geom1=\"floor\" geom2=\"torso\"/>", "<pair geom1=\"floor\" geom2=\"torso\" condim=\"4\"/>"),
          "condim 4");
  refuses(model_error("<pair geom1=\"floor\" geom2=\"torso\"/>", "<pair geom1=\"ballast\" geom2=\"torso\"/>"),
          "the geom types of 'torso' and 'ballast'");
  refuses(model_error("size=\"0.25 0.25 0.25\"", "size=\"0.25 0.25 0.2\""), "the geom types of 'floor' and 'torso'");
  // The original geometry: its dynamic pairs include the fixed ellipsoid above the maze.
  std::string error = "accepted";
  try {
    const AntModel model(box_walls_model_path());
    const SoaAntModel soa(*model.compiled());
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  refuses(error, "the geom types of");
}

TEST(SoaAnt, ADivergedAntStopsWhereMujocoWouldResetIt) {
  auto model = std::make_shared<const SoaAntModel>(*shipped().compiled());
  SoaAntBatch ants(model, 2, nullptr, kFrameSkip);
  double qpos[kPositions], qvel[kDofs] = {0};
  std::copy_n(model->qpos0.data(), kPositions, qpos);
  qvel[6] = 2e10;  // beyond MuJoCo's 1e10
  ants.set_state(0, qpos, qvel);
  EXPECT_TRUE(ants.diverged(0));
  EXPECT_FALSE(ants.diverged(1));
  const double actions[8] = {0};
  ants.step(0, actions);
  ants.step(1, actions);
  EXPECT_EQ(ants.qvel(0)[6], 2e10);  // left as it was
  EXPECT_TRUE(ants.settled(0));
  EXPECT_FALSE(ants.diverged(1));
  qvel[6] = 0;
  qpos[8] = std::nan("");
  ants.set_state(1, qpos, qvel);
  EXPECT_TRUE(ants.diverged(1));
}

// The lanes of a group are independent: ants stepped four at a time end
// bit for bit where each ends stepped alone, a diverging one among them.
TEST(SoaAnt, AntsSteppedTogetherEndAsEachAlone) {
  auto model = std::make_shared<const SoaAntModel>(*shipped().compiled());
  const std::size_t count = 7;  // a full group of four and one of three
  SoaAntBatch together(model, count, nullptr, kFrameSkip), alone(model, count, nullptr, kFrameSkip);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (std::size_t i = 0; i < count; ++i) {
    double qpos[kPositions], qvel[kDofs];
    for (int k = 0; k < kPositions; ++k) qpos[k] = model->qpos0[k] + 0.1 * unit(rng);
    for (int k = 0; k < kDofs; ++k) qvel[k] = unit(rng);
    together.set_state(i, qpos, qvel);
    alone.set_state(i, qpos, qvel);
  }
  std::vector<std::size_t> ids = {6, 0, 1, 2, 3, 4, 5};
  std::vector<double> actions(8 * count);
  for (int step = 0; step < 150; ++step) {
    for (double& a : actions) a = unit(rng);
    if (step == 60) actions[8 * 3] = 1e300;  // ids[3], ant 2: the motor clamps, the ant does not diverge
    together.step_together(ids.data(), count, actions.data());
    for (std::size_t k = 0; k < count; ++k) alone.step(ids[k], &actions[8 * k]);
  }
  for (std::size_t i = 0; i < count; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(together.diverged(i), alone.diverged(i));
    for (int k = 0; k < kPositions; ++k) ASSERT_EQ(together.qpos(i)[k], alone.qpos(i)[k]) << k;
    for (int k = 0; k < kDofs; ++k) ASSERT_EQ(together.qvel(i)[k], alone.qvel(i)[k]) << k;
  }
  // An ant that diverges leaves its group's others as they would be alone.
  double qpos[kPositions], qvel[kDofs] = {0};
  std::copy_n(model->qpos0.data(), kPositions, qpos);
  qvel[7] = 9e9;  // sound now, beyond MuJoCo's 1e10 within a step
  together.set_state(1, qpos, qvel);
  alone.set_state(1, qpos, qvel);
  for (int step = 0; step < 5; ++step) {
    together.step_together(ids.data(), count, actions.data());
    for (std::size_t k = 0; k < count; ++k) alone.step(ids[k], &actions[8 * k]);
  }
  EXPECT_TRUE(together.diverged(1));
  for (std::size_t i = 0; i < count; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(together.diverged(i), alone.diverged(i));
    for (int k = 0; k < kPositions; ++k) ASSERT_EQ(together.qpos(i)[k], alone.qpos(i)[k]) << k;
  }
}

TEST(SoaAnt, OneAndTwoThreadsAreBitIdentical) {
  auto model = std::make_shared<const AntModel>(default_model_path());
  serene::testing::expect_same_outcomes_on_one_and_two_threads(
      serene::testing::normal_genomes(11, kNetwork.genome_size(), 8), [&](int threads) {
        AntmazeSettings settings;
        settings.backend = Backend::soa;
        settings.episode_steps = 60;
        settings.threads = threads;
        return std::make_unique<AntmazeEvaluator>(model, settings);
      });
}

}  // namespace
}  // namespace serene::antmaze::soa
