// The shipped MJCF compiles to the original ant maze (docs/spec.md §2.4, tests/data/README.md).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tasks/antmaze/ant_model.hpp"
#include "tasks/antmaze/ant_simulator.hpp"
#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/mujoco_errors.hpp"

namespace serene::antmaze {
namespace {

const mjModel& shipped() {
  static const AntModel model(default_model_path());
  return *model.compiled();
}

int id_of(mjtObj type, const std::string& name) {
  const int id = mj_name2id(&shipped(), type, name.c_str());
  EXPECT_GE(id, 0) << name;
  return id;
}

double degrees(double d) { return d * M_PI / 180; }

TEST(AntModel, SizesOptionsAndStartPose) {
  const mjModel& m = shipped();
  EXPECT_EQ(m.nq, 15);
  EXPECT_EQ(m.nv, 14);
  EXPECT_EQ(m.nu, 8);
  EXPECT_EQ(m.opt.timestep, 0.005);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(m.opt.iterations, 100);
  EXPECT_EQ(m.opt.tolerance, 1e-8);
  EXPECT_EQ(m.opt.gravity[0], 0);
  EXPECT_EQ(m.opt.gravity[1], 0);
  EXPECT_EQ(m.opt.gravity[2], -9.81);
  const double qpos0[15] = {-25, -25, 0.6, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < m.nq; ++i) EXPECT_EQ(m.qpos0[i], qpos0[i]) << i;
}

TEST(AntModel, BodyMassesAfterTheOriginalsSettotalmass) {
  // Exact: the same geoms, densities and settotalmass = 25755 over the same
  // bodies (the ballast included) give the original's doubles.
  const mjModel& m = shipped();
  EXPECT_EQ(m.body_mass[id_of(mjOBJ_BODY, "torso")], 14.910288321409963);
  for (const char* leg : {"1", "2", "3", "4"}) {
    SCOPED_TRACE(std::string("leg ") + leg);
    EXPECT_EQ(m.body_mass[id_of(mjOBJ_BODY, std::string("leg_") + leg)], 1.7805634366512926);
    EXPECT_EQ(m.body_mass[id_of(mjOBJ_BODY, std::string("thigh_") + leg)], 1.7805634366512926);
    EXPECT_EQ(m.body_mass[id_of(mjOBJ_BODY, std::string("foot_") + leg)], 3.0735217558215857);
  }
  const int ballast = id_of(mjOBJ_BODY, "ballast");
  double ant = 0;
  for (int b = 1; b < m.nbody; ++b)
    if (b != ballast) ant += m.body_mass[b];
  EXPECT_EQ(ant, 41.448882837906645);
  EXPECT_EQ(m.body_mass[ballast], 25713.551117162093);
  EXPECT_EQ(m.body_weldid[ballast], 0);  // fixed to the world
}

TEST(AntModel, JointsAndTheirLimits) {
  const mjModel& m = shipped();
  EXPECT_EQ(m.jnt_type[0], mjJNT_FREE);
  EXPECT_EQ(m.jnt_bodyid[0], id_of(mjOBJ_BODY, "torso"));
  for (int dof = 0; dof < 6; ++dof) {
    EXPECT_EQ(m.dof_armature[dof], 0);
    EXPECT_EQ(m.dof_damping[dof], 0);
  }
  struct Hinge {
    const char* name;
    double lower, upper;
  };
  const Hinge hinges[] = {{"hip_1", -30, 30},   {"ankle_1", 30, 70}, {"hip_2", -30, 30},   {"ankle_2", -70, -30},
                          {"hip_3", -30, 30},   {"ankle_3", -70, -30}, {"hip_4", -30, 30}, {"ankle_4", 30, 70}};
  for (const Hinge& hinge : hinges) {
    SCOPED_TRACE(hinge.name);
    const int j = id_of(mjOBJ_JOINT, hinge.name);
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m.jnt_limited[j]);
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j], degrees(hinge.lower));
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j + 1], degrees(hinge.upper));
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 1);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 1);
  }
}

TEST(AntModel, MotorsInTheControllersOrder) {
  const mjModel& m = shipped();
  const char* order[] = {"hip_4", "ankle_4", "hip_1", "ankle_1", "hip_2", "ankle_2", "hip_3", "ankle_3"};
  for (int a = 0; a < m.nu; ++a) {
    SCOPED_TRACE(order[a]);
    EXPECT_EQ(m.actuator_trntype[a], mjTRN_JOINT);
    EXPECT_EQ(m.actuator_trnid[2 * a], id_of(mjOBJ_JOINT, order[a]));
    EXPECT_EQ(m.actuator_gear[6 * a], 150);
    EXPECT_TRUE(m.actuator_ctrllimited[a]);
    EXPECT_EQ(m.actuator_ctrlrange[2 * a], -1);
    EXPECT_EQ(m.actuator_ctrlrange[2 * a + 1], 1);
  }
}

TEST(AntModel, AntGeoms) {
  const mjModel& m = shipped();
  const int torso = id_of(mjOBJ_GEOM, "torso"), head = id_of(mjOBJ_GEOM, "head");
  EXPECT_EQ(m.geom_type[torso], mjGEOM_ELLIPSOID);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m.geom_size[3 * torso + k], 0.25);
  EXPECT_EQ(m.geom_type[head], mjGEOM_SPHERE);
  EXPECT_EQ(m.geom_size[3 * head], 0.25);
  for (const char* leg : {"1", "2", "3", "4"}) {
    // Capsules of radius 0.08; MuJoCo stores half the segment length.
    for (auto [prefix, length] : {std::pair{"leg_", 0.2}, std::pair{"thigh_", 0.2}, std::pair{"foot_", 0.4}}) {
      const int g = id_of(mjOBJ_GEOM, std::string(prefix) + leg);
      EXPECT_EQ(m.geom_type[g], mjGEOM_CAPSULE);
      EXPECT_EQ(m.geom_size[3 * g], 0.08);
      EXPECT_NEAR(m.geom_size[3 * g + 1], length * std::sqrt(2.0) / 2, 1e-15);
    }
  }
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] == 0 || m.body_weldid[m.geom_bodyid[g]] == 0) continue;  // floor, walls, ballast
    SCOPED_TRACE(mj_id2name(&m, mjOBJ_GEOM, g));
    EXPECT_EQ(m.geom_contype[g], 1);
    EXPECT_EQ(m.geom_conaffinity[g], 0);  // never collide with each other
    EXPECT_EQ(m.geom_condim[g], 3);
    EXPECT_EQ(m.geom_margin[g], 0.01);
    EXPECT_EQ(m.geom_friction[3 * g], 1);
    EXPECT_EQ(m.geom_friction[3 * g + 1], 0.5);
    EXPECT_EQ(m.geom_friction[3 * g + 2], 0.5);
  }
}

TEST(AntModel, FloorAndWalls) {
  const mjModel& m = shipped();
  const int floor = id_of(mjOBJ_GEOM, "floor");
  EXPECT_EQ(m.geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m.geom_pos[3 * floor], 5);
  EXPECT_EQ(m.geom_pos[3 * floor + 1], 5);
  EXPECT_EQ(m.geom_size[3 * floor], 35);
  EXPECT_EQ(m.geom_size[3 * floor + 1], 35);
  struct Wall {
    const char* name;
    double x, y, half_x, half_y;
  };
  const Wall walls[] = {{"wall_north", 5, 40, 35, 0.3},       {"wall_south", 5, -30, 35, 0.3},
                        {"wall_east", 40, 5, 0.3, 35},        {"wall_west", -30, 5, 0.3, 35},
                        {"wall_inner_west", -15, 20, 0.3, 17}, {"wall_inner_south", -3, -15, 13, 0.3},
                        {"wall_inner_east", 10, -15, 0.3, 15}};
  int boxes = 0;
  for (int g = 0; g < m.ngeom; ++g) boxes += m.geom_type[g] == mjGEOM_BOX;
  EXPECT_EQ(boxes, 7);
  for (const Wall& wall : walls) {
    SCOPED_TRACE(wall.name);
    const int g = id_of(mjOBJ_GEOM, wall.name);
    EXPECT_EQ(m.geom_type[g], mjGEOM_BOX);
    EXPECT_EQ(m.geom_bodyid[g], 0);
    EXPECT_EQ(m.geom_conaffinity[g], 1);
    EXPECT_EQ(m.geom_pos[3 * g], wall.x);
    EXPECT_EQ(m.geom_pos[3 * g + 1], wall.y);
    EXPECT_EQ(m.geom_pos[3 * g + 2], 0);
    EXPECT_EQ(m.geom_size[3 * g], wall.half_x);
    EXPECT_EQ(m.geom_size[3 * g + 1], wall.half_y);
    EXPECT_EQ(m.geom_size[3 * g + 2], 2);
  }
}

TEST(AntModel, EachSimulationReservesFewMegabytes) {
  // MuJoCo's default stack alone would be 10.6 MB per mjData.
  const mjModel& m = shipped();
  mjData* d = mj_makeData(&m);
  ASSERT_NE(d, nullptr);
  EXPECT_LT(d->nbuffer + d->nstack * sizeof(mjtNum), 5u << 20);
  mj_deleteData(d);
}

TEST(AntModel, RejectsFilesThatAreNotTheAnt) {
  auto error_of = [](const std::string& path) {
    try {
      AntModel model(path);
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error_of("/nonexistent/ant.xml").rfind("cannot load ant model /nonexistent/ant.xml: ", 0), 0u);
  EXPECT_EQ(error_of("/nonexistent/ant.xml").find('\n'), std::string::npos);
  const auto ball = std::filesystem::temp_directory_path() / ("serene_ball_" + std::to_string(getpid()) + ".xml");
  std::ofstream(ball) << "<mujoco><worldbody><body><joint type='free'/><geom size='1'/></body></worldbody></mujoco>";
  EXPECT_NE(error_of(ball.string()).find("expected 15 positions, 14 velocities and 8 motors, got 7, 6 and 0"),
            std::string::npos);
  std::filesystem::remove(ball);
}

// The shipped model with a stack of `nstack` numbers: too small (1000)
// overflows within the first few control steps.
std::string model_with_stack(int nstack) {
  std::ifstream in(default_model_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string shipped_stack = "nstack=\"100000\"";
  const std::size_t at = xml.find(shipped_stack);
  EXPECT_NE(at, std::string::npos);
  xml.replace(at, shipped_stack.size(), "nstack=\"" + std::to_string(nstack) + "\"");
  const auto path = std::filesystem::temp_directory_path() /
                    ("serene_ant_stack" + std::to_string(nstack) + "_" + std::to_string(getpid()) + ".xml");
  std::ofstream(path) << xml;
  return path.string();
}

// The torso's x after `steps` control steps of constant full actions.
double torso_x_after(const AntModel& model, int steps) {
  AntSimulator ant(model);
  ant.reset(nullptr);
  const double actions[kMotors] = {1, -1, 1, -1, 1, -1, 1, -1};
  for (int s = 0; s < steps; ++s) ant.step(actions);
  return ant.torso_x();
}

TEST(MujocoErrors, AFatalErrorThrowsOnItsThreadWhileAnotherSimulationGoesOn) {
  const std::string small_stack = model_with_stack(1000);
  const AntModel overflowing(small_stack);
  const AntModel good(default_model_path());
  const double alone = torso_x_after(good, 200);

  std::string error;
  double beside = 0, after_the_error = 0;
  std::thread failing([&] {
    try {
      torso_x_after(overflowing, 200);
    } catch (const MujocoError& fatal) {
      error = fatal.what();
    }
    after_the_error = torso_x_after(good, 200);  // nothing of the error is left on this thread
  });
  std::thread other([&] { beside = torso_x_after(good, 200); });
  failing.join();
  other.join();
  EXPECT_EQ(error, "antmaze: MuJoCo fatal error: Stack overflow");
  EXPECT_EQ(beside, alone);  // bit for bit
  EXPECT_EQ(after_the_error, alone);
  std::filesystem::remove(small_stack);
}

}  // namespace
}  // namespace serene::antmaze
