#include "tasks/antmaze/soa_ant_model.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "tasks/antmaze/mujoco_errors.hpp"
#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

[[noreturn]] void unsupported(const std::string& what) {
  throw std::runtime_error("the SoA ant backend does not simulate " + what + " (use --backend mujoco)");
}

std::string name_of(const mjModel& m, mjtObj type, int id) {
  const char* name = mj_id2name(&m, type, id);
  return name ? std::string("'") + name + "'" : "#" + std::to_string(id);
}

Vec3 vec3(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Quat quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }

// MuJoCo's clamps of solref and solimp when it builds a row (getsolparam),
// then the row's K and B (mj_makeImpedance), for the standard solref format.
Softness softness(const mjModel& m, const mjtNum* solref, const mjtNum* solimp, const std::string& owner) {
  if (!(solref[0] > 0 && solref[1] > 0)) unsupported("the direct solref format, in " + owner);
  const double timeconst = std::max(solref[0], 2 * m.opt.timestep), dampratio = solref[1];
  Softness s;
  s.imp_min = std::min(mjMAXIMP, std::max(mjMINIMP, solimp[0]));
  s.imp_max = std::min(mjMAXIMP, std::max(mjMINIMP, solimp[1]));
  s.width = std::max(0.0, solimp[2]);
  s.mid = std::min(mjMAXIMP, std::max(mjMINIMP, solimp[3]));
  s.power = std::max(1.0, solimp[4]);
  s.below_mid_scale = 1 / std::pow(s.mid, s.power - 1);
  s.above_mid_scale = 1 / std::pow(1 - s.mid, s.power - 1);
  s.stiffness = 1 / std::max(mjMINVAL, s.imp_max * s.imp_max * timeconst * timeconst * dampratio * dampratio);
  s.damping = 2 / std::max(mjMINVAL, s.imp_max * timeconst);
  return s;
}

void check_options(const mjModel& m) {
  if (m.opt.integrator != mjINT_RK4) unsupported("an integrator other than RK4");
  if (m.opt.cone != mjCONE_PYRAMIDAL) unsupported("elliptic friction cones");
  if (m.opt.disableflags != 0) unsupported("disabled engine features (option/flag)");
  if (m.opt.enableflags != 0) unsupported("enabled engine options (override, energy, ...)");
  if (m.opt.noslip_iterations != 0) unsupported("the noslip solver");
  if (m.opt.density != 0 || m.opt.viscosity != 0 || m.opt.wind[0] != 0 || m.opt.wind[1] != 0 || m.opt.wind[2] != 0)
    unsupported("fluid forces (density, viscosity, wind)");
  if (m.na != 0) unsupported("actuator activations");
  if (m.neq != 0) unsupported("equality constraints");
  if (m.ntendon != 0) unsupported("tendons");
  if (m.nmocap != 0) unsupported("mocap bodies");
  if (m.nexclude != 0) unsupported("contact exclusions");
  if (m.nq != kPositions || m.nv != kDofs) unsupported("a model other than the ant's 15 positions and 14 dofs");
}

// World-fixed geoms' poses: MuJoCo's kinematics once, at qpos0.
struct StaticPoses {
  explicit StaticPoses(const mjModel& m) : data(nullptr, mj_deleteData) {
    struct Call {
      const mjModel* m;
      mjData* d;
    } call{&m, nullptr};
    call_mujoco([](void* context) {
      Call& c = *static_cast<Call*>(context);
      c.d = mj_makeData(c.m);
      if (c.d) mj_kinematics(c.m, c.d);
    }, &call);
    data.reset(call.d);
    if (!data) throw std::runtime_error("MuJoCo could not allocate the ant's simulation data");
  }
  std::unique_ptr<mjData, void (*)(mjData*)> data;
};

}  // namespace

SoaAntModel::SoaAntModel(const mjModel& m) {
  check_options(m);
  timestep = m.opt.timestep;
  gravity = vec3(m.opt.gravity);
  impratio = m.opt.impratio;
  if (!(impratio > 0)) unsupported("impratio <= 0");

  // The ant: the free joint's body and its subtree.
  if (m.njnt < 1 || m.jnt_type[0] != mjJNT_FREE || m.body_jntnum[m.jnt_bodyid[0]] != 1)
    unsupported("a model whose first joint is not the torso's only, free, joint");
  const int root = m.jnt_bodyid[0];
  // A body welded to its parent (no joint) moves with it: it is merged into
  // it, its mass and inertia joined to the parent's, its geoms moved into the
  // parent's frame. frame_pos, frame_quat: each MuJoCo body's frame in its merged body's.
  std::vector<int> ant_index(m.nbody, -1);
  std::vector<Vec3> frame_pos(m.nbody, Vec3{0, 0, 0});
  std::vector<Quat> frame_quat(m.nbody, Quat{1, 0, 0, 0});
  struct MassPart {
    double mass;
    Vec3 com;
    Mat3 inertia;  // about its own centre, in the merged body's frame
  };
  std::vector<std::vector<MassPart>> parts;
  for (int b = 0; b < m.nbody; ++b) {
    const int parent = m.body_parentid[b];
    if (b != root && (b == 0 || ant_index[parent] < 0)) {
      if (b != 0 && m.body_weldid[b] != 0) unsupported("moving body " + name_of(m, mjOBJ_BODY, b) + " outside the ant");
      continue;
    }
    if (m.body_jntnum[b] > 1) unsupported("body " + name_of(m, mjOBJ_BODY, b) + " with more than one joint");
    const Vec3 pos = b == root ? Vec3{0, 0, 0} : add(frame_pos[parent], rotate(to_matrix(frame_quat[parent]), vec3(m.body_pos + 3 * b)));
    const Quat orientation = b == root ? Quat{1, 0, 0, 0} : multiply(frame_quat[parent], quat(m.body_quat + 4 * b));
    if (b != root && m.body_jntnum[b] == 0) {
      ant_index[b] = ant_index[parent];
      frame_pos[b] = pos;
      frame_quat[b] = orientation;
    } else {
      if (static_cast<int>(bodies.size()) == kMaxBodies) unsupported("an ant of more than 16 jointed bodies");
      ant_index[b] = static_cast<int>(bodies.size());
      AntBody body;
      body.parent = b == root ? -1 : ant_index[parent];
      body.pos = pos;
      body.quat = orientation;
      if (b == root) {
        body.dof = 0;
        if (m.jnt_stiffness[0] != 0) unsupported("stiffness on the free joint");
      } else {
        const int j = m.body_jntadr[b];
        if (m.jnt_type[j] != mjJNT_HINGE) unsupported("joint " + name_of(m, mjOBJ_JOINT, j) + ": only hinges");
        body.dof = m.jnt_dofadr[j];
        body.qpos = m.jnt_qposadr[j];
        body.axis = vec3(m.jnt_axis + 3 * j);
        body.anchor = vec3(m.jnt_pos + 3 * j);
        body.qpos0 = m.qpos0[m.jnt_qposadr[j]];
        if (m.jnt_stiffness[j] != 0) unsupported("joint stiffness, in " + name_of(m, mjOBJ_JOINT, j));
        if (m.jnt_limited[j]) {
          HingeLimit limit;
          limit.dof = body.dof;
          limit.qpos = m.jnt_qposadr[j];
          limit.lower = m.jnt_range[2 * j];
          limit.upper = m.jnt_range[2 * j + 1];
          limit.margin = m.jnt_margin[j];
          limit.invweight = m.dof_invweight0[body.dof];
          limit.softness = softness(m, m.jnt_solref + mjNREF * j, m.jnt_solimp + mjNIMP * j, name_of(m, mjOBJ_JOINT, j));
          limits.push_back(limit);
        }
      }
      bodies.push_back(body);
      parts.emplace_back();
    }
    // Its mass, in the frame of the body it belongs to: R diag(I) R' with R its principal axes there.
    const Mat3 axes = to_matrix(multiply(frame_quat[b], quat(m.body_iquat + 4 * b)));
    const mjtNum* principal = m.body_inertia + 3 * b;
    MassPart part{m.body_mass[b], add(frame_pos[b], rotate(to_matrix(frame_quat[b]), vec3(m.body_ipos + 3 * b))), {}};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) part.inertia[3 * r + c] += axes[3 * r + k] * principal[k] * axes[3 * c + k];
    parts[ant_index[b]].push_back(part);
  }
  // Each merged body's mass, centre and inertia about it (the parallel-axis theorem).
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    AntBody& body = bodies[i];
    Vec3 moment{0, 0, 0};
    for (const MassPart& part : parts[i]) {
      body.mass += part.mass;
      moment = add(moment, scale(part.com, part.mass));
    }
    body.ipos = body.mass > 0 ? scale(moment, 1 / body.mass) : Vec3{0, 0, 0};
    Mat3 total{};
    for (const MassPart& part : parts[i]) {
      const Vec3 d = sub(part.com, body.ipos);
      const double dd = dot(d, d);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) total[3 * r + c] += part.inertia[3 * r + c] + part.mass * ((r == c ? dd : 0) - d[r] * d[c]);
    }
    body.inertia = {total[0], total[4], total[8], total[1], total[2], total[5]};
  }
  for (int i = 0; i < kDofs; ++i) {
    armature[i] = m.dof_armature[i];
    damping[i] = m.dof_damping[i];
    dof_invweight[i] = m.dof_invweight0[i];
    dof_body[i] = ant_index[m.dof_bodyid[i]];
    if (m.dof_frictionloss[i] != 0) unsupported("dof friction loss");
  }
  for (int i = 0; i < kPositions; ++i) qpos0[i] = m.qpos0[i];

  if (m.nu > kMaxMotors) unsupported("more than " + std::to_string(kMaxMotors) + " actuators");
  for (int u = 0; u < m.nu; ++u) {
    if (m.actuator_trntype[u] != mjTRN_JOINT || m.actuator_dyntype[u] != mjDYN_NONE ||
        m.actuator_gaintype[u] != mjGAIN_FIXED || m.actuator_biastype[u] != mjBIAS_NONE)
      unsupported("actuator " + name_of(m, mjOBJ_ACTUATOR, u) + ": only motors on joints");
    const int j = m.actuator_trnid[2 * u];
    if (m.jnt_type[j] != mjJNT_HINGE) unsupported("a motor on a joint other than a hinge");
    Motor motor;
    motor.dof = m.jnt_dofadr[j];
    motor.gear = m.actuator_gear[6 * u];
    motor.gain = m.actuator_gainprm[mjNGAIN * u];
    motor.ctrl_limited = m.actuator_ctrllimited[u];
    motor.ctrl_lower = m.actuator_ctrlrange[2 * u];
    motor.ctrl_upper = m.actuator_ctrlrange[2 * u + 1];
    motor.force_limited = m.actuator_forcelimited[u];
    motor.force_lower = m.actuator_forcerange[2 * u];
    motor.force_upper = m.actuator_forcerange[2 * u + 1];
    motors.push_back(motor);
  }

  // Geoms: the ant's by body, the world's with their fixed poses.
  const StaticPoses poses(m);
  std::vector<int> geom_index(m.ngeom, -1);
  for (int g = 0; g < m.ngeom; ++g) {
    const int owner = m.geom_bodyid[g], body = ant_index[owner];
    const mjtNum* size = m.geom_size + 3 * g;
    if (body >= 0) {
      AntGeom geom;
      geom.body = body;
      geom.pos = add(frame_pos[owner], rotate(to_matrix(frame_quat[owner]), vec3(m.geom_pos + 3 * g)));
      geom.axis = column(to_matrix(multiply(frame_quat[owner], quat(m.geom_quat + 4 * g))), 2);
      geom.invweight_translation = m.body_invweight0[2 * owner];
      geom.bound = m.geom_rbound[g];
      geom.radius = size[0];
      if (m.geom_type[g] == mjGEOM_SPHERE || (m.geom_type[g] == mjGEOM_ELLIPSOID && size[1] == size[0] &&
                                              size[2] == size[0])) {
        geom.shape = AntShape::sphere;
      } else if (m.geom_type[g] == mjGEOM_CAPSULE) {
        geom.shape = AntShape::capsule;
        geom.half_length = size[1];
      } else {
        continue;  // refused below if a pair needs it
      }
      geom_index[g] = static_cast<int>(ant_geoms.size());
      ant_geoms.push_back(geom);
    } else if (m.geom_type[g] == mjGEOM_PLANE || m.geom_type[g] == mjGEOM_BOX) {
      WorldGeom geom;
      geom.shape = m.geom_type[g] == mjGEOM_PLANE ? WorldShape::plane : WorldShape::box;
      geom.pos = vec3(poses.data->geom_xpos + 3 * g);
      for (int k = 0; k < 9; ++k) geom.rot[k] = poses.data->geom_xmat[9 * g + k];
      geom.half_size = vec3(size);
      geom.bound = m.geom_rbound[g];
      geom_index[g] = static_cast<int>(world_geoms.size());
      world_geoms.push_back(geom);
    }
  }

  // A pair: its geoms as MuJoCo orders them (by type) and its resolved parameters.
  const auto add_pair = [&](int g1, int g2, int condim, const mjtNum* friction5, double margin, double gap,
                            const mjtNum* solref, const mjtNum* solimp) {
    const bool ant1 = ant_index[m.geom_bodyid[g1]] >= 0, ant2 = ant_index[m.geom_bodyid[g2]] >= 0;
    const std::string names = name_of(m, mjOBJ_GEOM, g1) + " and " + name_of(m, mjOBJ_GEOM, g2);
    if (ant1 == ant2) unsupported("contacts between " + names + " (only the ant against the world)");
    const int ant = ant1 ? g1 : g2, world = ant1 ? g2 : g1;
    if (geom_index[ant] < 0 || geom_index[world] < 0)
      unsupported("the geom types of " + names + " (the ant: spheres, capsules, round ellipsoids; the world: "
                  "planes and boxes)");
    if (condim != 1 && condim != 3) unsupported("condim " + std::to_string(condim) + ", in " + names);
    ContactPair pair;
    pair.ant_geom = geom_index[ant];
    pair.world_geom = geom_index[world];
    pair.ant_first = m.geom_type[ant] < m.geom_type[world];
    pair.condim = condim;
    pair.friction[0] = std::max(mjMINMU, friction5[0]);
    pair.friction[1] = std::max(mjMINMU, friction5[1]);
    pair.margin = margin;
    pair.gap = gap;
    pair.softness = softness(m, solref, solimp, "the contact of " + names);
    pairs.push_back(pair);
    world_geoms[pair.world_geom].margin = std::max(world_geoms[pair.world_geom].margin, margin);
  };
  if (m.opt.collision == mjCOL_PAIR) {
    for (int p = 0; p < m.npair; ++p)
      add_pair(m.pair_geom1[p], m.pair_geom2[p], m.pair_dim[p], m.pair_friction + 5 * p, m.pair_margin[p],
               m.pair_gap[p], m.pair_solref + mjNREF * p, m.pair_solimp + mjNIMP * p);
  } else {
    if (m.npair != 0) unsupported("predefined contact pairs beside the dynamic ones (collision=\"all\")");
    // MuJoCo's broadphase candidates: affinity, different welds, not parent and child.
    for (int g1 = 0; g1 < m.ngeom; ++g1)
      for (int g2 = g1 + 1; g2 < m.ngeom; ++g2) {
        const int w1 = m.body_weldid[m.geom_bodyid[g1]], w2 = m.body_weldid[m.geom_bodyid[g2]];
        const bool affinity = (m.geom_contype[g1] & m.geom_conaffinity[g2]) || (m.geom_contype[g2] & m.geom_conaffinity[g1]);
        const bool family = w1 && w2 && (m.body_weldid[m.body_parentid[w1]] == w2 || m.body_weldid[m.body_parentid[w2]] == w1);
        if (!affinity || w1 == w2 || family) continue;
        if (m.geom_priority[g1] != m.geom_priority[g2] || m.geom_solmix[g1] != m.geom_solmix[g2])
          unsupported("geom priorities or unequal solmix");
        const int condim = std::max(m.geom_condim[g1], m.geom_condim[g2]);
        mjtNum friction[5];
        for (int k = 0; k < 3; ++k) friction[2 * k] = std::max(m.geom_friction[3 * g1 + k], m.geom_friction[3 * g2 + k]);
        friction[1] = friction[0];
        friction[3] = friction[4];
        mjtNum solref[mjNREF], solimp[mjNIMP];
        for (int k = 0; k < mjNREF; ++k) solref[k] = 0.5 * m.geom_solref[mjNREF * g1 + k] + 0.5 * m.geom_solref[mjNREF * g2 + k];
        for (int k = 0; k < mjNIMP; ++k) solimp[k] = 0.5 * m.geom_solimp[mjNIMP * g1 + k] + 0.5 * m.geom_solimp[mjNIMP * g2 + k];
        add_pair(g1, g2, condim, friction, std::max(m.geom_margin[g1], m.geom_margin[g2]),
                 std::max(m.geom_gap[g1], m.geom_gap[g2]), solref, solimp);
      }
  }
  pair_words = (pairs.size() + 63) / 64;
  world_pair_bits.assign(world_geoms.size() * pair_words, 0);
  for (std::size_t p = 0; p < pairs.size(); ++p)
    world_pair_bits[pairs[p].world_geom * pair_words + p / 64] |= std::uint64_t{1} << (p % 64);
}

}  // namespace serene::antmaze::soa
