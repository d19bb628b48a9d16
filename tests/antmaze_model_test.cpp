// The shipped MJCF compiles to the original ant maze (docs/spec.md §2.4, tests/data/README.md).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

// The original's walls, as boxes centred on (x, y) with half-sizes (half_x, half_y, 2).
struct Wall {
  const char* name;
  double x, y, half_x, half_y;
};
const Wall kBorderWalls[] = {{"wall_north", 5, 40, 35, 0.3},
                             {"wall_south", 5, -30, 35, 0.3},
                             {"wall_east", 40, 5, 0.3, 35},
                             {"wall_west", -30, 5, 0.3, 35}};
const Wall kInnerWalls[] = {{"wall_inner_west", -15, 20, 0.3, 17},
                            {"wall_inner_south", -3, -15, 13, 0.3},
                            {"wall_inner_east", 10, -15, 0.3, 15}};

void expect_box_wall(const mjModel& m, const Wall& wall) {
  SCOPED_TRACE(wall.name);
  const int g = mj_name2id(&m, mjOBJ_GEOM, wall.name);
  ASSERT_GE(g, 0);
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

int count_boxes(const mjModel& m) {
  int boxes = 0;
  for (int g = 0; g < m.ngeom; ++g) boxes += m.geom_type[g] == mjGEOM_BOX;
  return boxes;
}

TEST(AntModel, FloorAndWalls) {
  const mjModel& m = shipped();
  const int floor = id_of(mjOBJ_GEOM, "floor");
  EXPECT_EQ(m.geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m.geom_pos[3 * floor], 5);
  EXPECT_EQ(m.geom_pos[3 * floor + 1], 5);
  EXPECT_EQ(m.geom_size[3 * floor], 35);
  EXPECT_EQ(m.geom_size[3 * floor + 1], 35);
  EXPECT_EQ(count_boxes(m), 3);
  for (const Wall& wall : kInnerWalls) expect_box_wall(m, wall);
}

TEST(AntModel, BorderPlanesAreTheBoxesInnerFaces) {
  // Each border plane passes through the centre of its box's face towards the
  // arena's centre, with that face's outward normal exactly (no rounding
  // from the rotation), so inside the arena it is the same surface.
  const mjModel& m = shipped();
  mjData* d = mj_makeData(&m);
  ASSERT_NE(d, nullptr);
  mj_forward(&m, d);
  for (const Wall& wall : kBorderWalls) {
    SCOPED_TRACE(wall.name);
    const int g = id_of(mjOBJ_GEOM, wall.name);
    EXPECT_EQ(m.geom_type[g], mjGEOM_PLANE);
    EXPECT_EQ(m.geom_bodyid[g], 0);
    EXPECT_EQ(m.geom_conaffinity[g], 1);
    const bool across_y = wall.half_x > wall.half_y;  // north or south: its inner face looks along y
    const int axis = across_y ? 1 : 0;
    const double centre = across_y ? wall.y : wall.x, half_thickness = across_y ? wall.half_y : wall.half_x;
    const double inward = centre > kArenaCentre ? -1 : 1;
    double face[3] = {wall.x, wall.y, 0};
    face[axis] = centre + inward * half_thickness;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d->geom_xpos[3 * g + k], face[k], 1e-12) << k;
      EXPECT_EQ(d->geom_xmat[9 * g + 3 * k + 2], k == axis ? inward : 0) << k;  // the plane's z axis
    }
  }
  mj_deleteData(d);
}

// The contacts of the ant's geoms with one wall, the torso placed at x.
struct WallContact {
  int ant_geom;
  double dist, pos[3], normal[3];  // the normal from the wall to the ant
};

std::vector<WallContact> wall_contacts(const mjModel& m, const char* wall, double x) {
  mjData* d = mj_makeData(&m);
  mj_resetData(&m, d);
  d->qpos[0] = x;
  mj_forward(&m, d);
  const int w = mj_name2id(&m, mjOBJ_GEOM, wall);
  std::vector<WallContact> contacts;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    if (contact.geom1 != w && contact.geom2 != w) continue;
    const bool wall_first = contact.geom1 == w;  // MuJoCo's normal points from geom1 to geom2
    WallContact found{wall_first ? contact.geom2 : contact.geom1, contact.dist, {}, {}};
    for (int k = 0; k < 3; ++k) {
      found.pos[k] = contact.pos[k];
      found.normal[k] = wall_first ? contact.frame[k] : -contact.frame[k];
    }
    contacts.push_back(found);
  }
  mj_deleteData(d);
  return contacts;
}

TEST(AntModel, AtABorderWallThePlaneGivesTheBoxsContacts) {
  // The torso 0.8 m from the west wall's face: two feet reach into it. The
  // plane comes first in MuJoCo's pairs and the box second, so only the
  // rounding differs.
  const AntModel boxes(box_walls_model_path());
  const std::vector<WallContact> plane = wall_contacts(shipped(), "wall_west", -28.9);
  const std::vector<WallContact> box = wall_contacts(*boxes.compiled(), "wall_west", -28.9);
  ASSERT_EQ(plane.size(), 2u);
  ASSERT_EQ(box.size(), plane.size());
  for (std::size_t c = 0; c < plane.size(); ++c) {
    SCOPED_TRACE(mj_id2name(&shipped(), mjOBJ_GEOM, plane[c].ant_geom));
    EXPECT_EQ(box[c].ant_geom, plane[c].ant_geom);
    EXPECT_LT(plane[c].dist, 0);
    EXPECT_NEAR(box[c].dist, plane[c].dist, 1e-14);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(box[c].pos[k], plane[c].pos[k], 1e-13) << k;
      EXPECT_NEAR(box[c].normal[k], plane[c].normal[k], 1e-15) << k;
    }
  }
}

bool is_wall(const mjModel& m, int g) { return std::string(mj_id2name(&m, mjOBJ_GEOM, g)).rfind("wall", 0) == 0; }

TEST(AntModel, ContactPairsAreEachAntGeomWithTheFloorAndEachWall) {
  // In the broadphase's order (ant body, world geom, the body's geom), with
  // the parameters MuJoCo would mix from the two geoms.
  const mjModel& m = shipped();
  EXPECT_EQ(m.opt.collision, mjCOL_PAIR);
  std::vector<int> world;
  for (int g = 0; g < m.ngeom; ++g)
    if (m.geom_bodyid[g] == 0) world.push_back(g);
  ASSERT_EQ(world.size(), 8u);
  const int ballast = id_of(mjOBJ_BODY, "ballast");
  int p = 0;
  for (int b = 1; b < m.nbody; ++b) {
    if (b == ballast) continue;
    for (int w : world)
      for (int a = m.body_geomadr[b]; a < m.body_geomadr[b] + m.body_geomnum[b]; ++a, ++p) {
        SCOPED_TRACE(std::string(mj_id2name(&m, mjOBJ_GEOM, a)) + " with " + mj_id2name(&m, mjOBJ_GEOM, w));
        ASSERT_LT(p, m.npair);
        EXPECT_EQ(m.pair_geom1[p], w);
        EXPECT_EQ(m.pair_geom2[p], a);
        EXPECT_EQ(m.pair_dim[p], std::max(m.geom_condim[a], m.geom_condim[w]));
        EXPECT_EQ(m.pair_margin[p], std::max(m.geom_margin[a], m.geom_margin[w]));
        EXPECT_EQ(m.pair_gap[p], 0);
        const double* f1 = m.geom_friction + 3 * a;
        const double* f2 = m.geom_friction + 3 * w;
        const double mixed[5] = {std::max(f1[0], f2[0]), std::max(f1[0], f2[0]), std::max(f1[1], f2[1]),
                                 std::max(f1[2], f2[2]), std::max(f1[2], f2[2])};
        for (int k = 0; k < 5; ++k) EXPECT_EQ(m.pair_friction[5 * p + k], mixed[k]) << k;
        // Both geoms have MuJoCo's default solver parameters, so their mix is those.
        for (int k = 0; k < mjNREF; ++k) {
          EXPECT_EQ(m.pair_solref[mjNREF * p + k], m.geom_solref[mjNREF * a + k]);
          EXPECT_EQ(m.geom_solref[mjNREF * w + k], m.geom_solref[mjNREF * a + k]);
        }
        for (int k = 0; k < mjNIMP; ++k) {
          EXPECT_EQ(m.pair_solimp[mjNIMP * p + k], m.geom_solimp[mjNIMP * a + k]);
          EXPECT_EQ(m.geom_solimp[mjNIMP * w + k], m.geom_solimp[mjNIMP * a + k]);
        }
      }
  }
  EXPECT_EQ(p, m.npair);
  EXPECT_EQ(m.npair, 14 * 8);
}

// The torso's final (x, y, z) after 30 control steps of random controls from
// the free joint's pose `start` (x, y, z, quaternion), the legs at rest;
// counts the contacts with a wall on the way.
std::array<double, 3> pushed_ant(const mjModel& m, const std::array<double, 7>& start, std::uint64_t seed,
                                 int& wall_contacts) {
  mjData* d = mj_makeData(&m);
  mj_resetData(&m, d);
  std::copy(start.begin(), start.end(), d->qpos);
  mju_normalize4(d->qpos + 3);
  mj_forward(&m, d);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> control(-1, 1);
  for (int step = 0; step < 30; ++step) {
    for (int a = 0; a < m.nu; ++a) d->ctrl[a] = control(random);
    for (int k = 0; k < kFrameSkip; ++k) {
      mj_step(&m, d);
      for (int c = 0; c < d->ncon; ++c)
        wall_contacts += is_wall(m, d->contact[c].geom1) || is_wall(m, d->contact[c].geom2);
    }
  }
  const std::array<double, 3> torso{d->qpos[0], d->qpos[1], d->qpos[2]};
  mj_deleteData(d);
  return torso;
}

TEST(AntModel, ThePairsGiveTheBroadphasesDoubles) {
  // The same model with MuJoCo's broadphase instead of the pairs: the ant
  // thrown at random heights and orientations against each border wall, into
  // corners and against the inner walls, where several of its geoms touch the
  // floor and a wall at once. In the order MuJoCo's compiler leaves the pairs,
  // 6 of these 10 runs differ.
  const mjModel& pairs = shipped();
  mjModel* broadphase = mj_copyModel(nullptr, &pairs);
  ASSERT_NE(broadphase, nullptr);
  broadphase->npair = 0;
  broadphase->opt.collision = mjCOL_ALL;
  const double spots[][2] = {{-29.2, -25}, {-25, -29.2}, {39.2, 5},    {5, 39.2},  {39.2, 39.2},
                             {-29.2, -29.2}, {-5, -14.6}, {-5, -15.4}, {-14.6, 20}, {10.4, -15}};
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  int with_pairs = 0, with_broadphase = 0;
  for (std::uint64_t run = 0; run < 10; ++run) {
    const std::array<double, 7> start{spots[run][0],   spots[run][1],   0.6 + 0.3 * uniform(random),
                                      uniform(random), uniform(random), uniform(random), uniform(random)};
    SCOPED_TRACE("run " + std::to_string(run));
    EXPECT_EQ(pushed_ant(pairs, start, run, with_pairs), pushed_ant(*broadphase, start, run, with_broadphase));
  }
  EXPECT_GT(with_pairs, 100);
  EXPECT_EQ(with_pairs, with_broadphase);
  mj_deleteModel(broadphase);
}

TEST(AntModel, TheBoxWallsModelHasTheOriginalsGeometry) {
  const AntModel boxes(box_walls_model_path());
  const mjModel& m = *boxes.compiled();
  EXPECT_EQ(count_boxes(m), 7);
  for (const Wall& wall : kBorderWalls) expect_box_wall(m, wall);
  for (const Wall& wall : kInnerWalls) expect_box_wall(m, wall);
  // The rest is the shipped model's: the ant, its masses, the options.
  const mjModel& shipped_model = shipped();
  ASSERT_EQ(m.nbody, shipped_model.nbody);
  for (int b = 0; b < m.nbody; ++b) EXPECT_EQ(m.body_mass[b], shipped_model.body_mass[b]) << b;
  EXPECT_EQ(m.opt.integrator, shipped_model.opt.integrator);
  EXPECT_EQ(m.opt.timestep, shipped_model.opt.timestep);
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
