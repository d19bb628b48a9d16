#include "tasks/antmaze/soa_ant_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

template <class T>
using SpatialOf = std::array<T, 6>;
using L3 = Vec3Of<Lanes>;
using LQuat = QuatOf<Lanes>;
using LMat3 = Mat3Of<Lanes>;
using LSpatial = SpatialOf<Lanes>;

template <class T>
[[gnu::always_inline]] inline Vec3Of<T> angular(const SpatialOf<T>& s) { return {s[0], s[1], s[2]}; }
template <class T>
[[gnu::always_inline]] inline Vec3Of<T> linear(const SpatialOf<T>& s) { return {s[3], s[4], s[5]}; }
template <class T>
[[gnu::always_inline]] inline SpatialOf<T> spatial(const Vec3Of<T>& a, const Vec3Of<T>& l) { return {a[0], a[1], a[2], l[0], l[1], l[2]}; }
template <class T>
[[gnu::always_inline]] inline SpatialOf<T> add6(const SpatialOf<T>& a, const SpatialOf<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4], a[5] + b[5]};
}
template <class T>
[[gnu::always_inline]] inline SpatialOf<T> scaled(const SpatialOf<T>& a, const T& s) {
  return {a[0] * s, a[1] * s, a[2] * s, a[3] * s, a[4] * s, a[5] * s};
}
template <class T>
[[gnu::always_inline]] inline T dot6(const SpatialOf<T>& a, const SpatialOf<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
}
// v x m for motions, v x* f for forces.
template <class T>
[[gnu::always_inline]] inline SpatialOf<T> cross_motion(const SpatialOf<T>& v, const SpatialOf<T>& m) {
  const Vec3Of<T> w = angular(v);
  return spatial(cross(w, angular(m)), add(cross(w, linear(m)), cross(linear(v), angular(m))));
}
template <class T>
[[gnu::always_inline]] inline SpatialOf<T> cross_force(const SpatialOf<T>& v, const SpatialOf<T>& f) {
  const Vec3Of<T> w = angular(v);
  return spatial(add(cross(w, angular(f)), cross(linear(v), linear(f))), cross(w, linear(f)));
}

L3 lanes_of(const Vec3& v) { return {v[0], v[1], v[2]}; }
LQuat lanes_of(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }

// normalize(Quat&) of soa_ant_math.hpp, lane by lane.
void normalize_lanes(LQuat& q) {
  const Lanes n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const Lanes inverse = 1 / n;
  for (int c = 0; c < 4; ++c) q[c] = where_less(n, kMinValue, c == 0 ? 1.0 : 0.0, q[c] * inverse);
}
// axis_angle() of soa_ant_math.hpp, lane by lane (the C library's sin and cos).
LQuat axis_angle_lanes(const Vec3& axis, const Lanes& angle) {
  const Lanes half = angle * 0.5;
  Lanes s, c;
  for (int l = 0; l < kLanes; ++l) {
    s[l] = std::sin(half[l]);
    c[l] = std::cos(half[l]);
  }
  return {where_equal(angle, 0.0, 1.0, c), where_equal(angle, 0.0, 0.0, axis[0] * s),
          where_equal(angle, 0.0, 0.0, axis[1] * s), where_equal(angle, 0.0, 0.0, axis[2] * s)};
}

// A rigid body's inertia about p: the rotational part (symmetric, 6 numbers
// xx yy zz xy xz yz), the first moment h = m (c - p), the mass.
struct Inertia {
  std::array<Lanes, 6> rotational;
  L3 moment;
  Lanes mass;
  void include(const Inertia& o) {
    for (int k = 0; k < 6; ++k) rotational[k] += o.rotational[k];
    for (int k = 0; k < 3; ++k) moment[k] += o.moment[k];
    mass += o.mass;
  }
  [[gnu::always_inline]] LSpatial times(const LSpatial& v) const {
    const L3 w = angular(v), l = linear(v);
    const auto& i = rotational;
    const L3 iw = {i[0] * w[0] + i[3] * w[1] + i[4] * w[2], i[3] * w[0] + i[1] * w[1] + i[5] * w[2],
                   i[4] * w[0] + i[5] * w[1] + i[2] * w[2]};
    return spatial(soa::add(iw, cross(moment, l)), sub(scale(l, mass), cross(moment, w)));
  }
};

// The body's inertia R I R' about its centre (I in its own frame, R its
// rotation), then about p by the parallel-axis term m (|r|^2 E - r r').
Inertia body_inertia(const AntBody& body, const LMat3& r, const L3& offset) {
  const auto& i = body.inertia;
  const double local[9] = {i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]};
  Lanes ri[9];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) ri[3 * a + c] = r[3 * a] * local[c] + r[3 * a + 1] * local[3 + c] + r[3 * a + 2] * local[6 + c];
  const auto entry = [&](int a, int c) { return ri[3 * a] * r[3 * c] + ri[3 * a + 1] * r[3 * c + 1] + ri[3 * a + 2] * r[3 * c + 2]; };
  Inertia inertia;
  const Lanes rr = dot(offset, offset);
  const double m = body.mass;
  const L3& o = offset;
  inertia.mass = m;
  inertia.moment = scale(offset, Lanes(m));
  inertia.rotational = {entry(0, 0) + m * (rr - o[0] * o[0]), entry(1, 1) + m * (rr - o[1] * o[1]),
                        entry(2, 2) + m * (rr - o[2] * o[2]), entry(0, 1) - m * o[0] * o[1],
                        entry(0, 2) - m * o[0] * o[2],        entry(1, 2) - m * o[1] * o[2]};
  return inertia;
}

// The poses of the lanes' ants from their qpos (lanes), the torso's quaternion
// normalised in qpos.
void compute_pose(const SoaAntModel& model, Lanes* qpos, DynamicsLanes& pose) {
  LQuat root = {qpos[3], qpos[4], qpos[5], qpos[6]};
  normalize_lanes(root);
  for (int k = 0; k < 4; ++k) qpos[3 + k] = root[k];
  const int bodies = static_cast<int>(model.bodies.size());
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    L3 pos;
    LQuat quat;
    if (body.parent < 0) {
      pos = {qpos[0], qpos[1], qpos[2]};
      quat = root;
    } else {
      pos = add(pose.xpos[body.parent], rotate(pose.xrot[body.parent], lanes_of(body.pos)));
      quat = multiply(pose.xquat[body.parent], lanes_of(body.quat));
      if (body.dof >= 0) {
        // The rotation about the anchor moves the body's origin unless the anchor is at it.
        const bool off_origin = body.anchor != Vec3{0, 0, 0};
        const L3 offset = off_origin ? rotate(to_matrix(quat), lanes_of(body.anchor)) : L3{0.0, 0.0, 0.0};
        pose.hinge_anchor[b] = add(pos, offset);
        const int q = body.qpos;
        quat = multiply(quat, axis_angle_lanes(body.axis, qpos[q] - model.qpos0[q]));
        if (off_origin) pos = add(pos, sub(offset, rotate(to_matrix(quat), lanes_of(body.anchor))));
      }
    }
    normalize_lanes(quat);
    pose.xpos[b] = pos;
    pose.xquat[b] = quat;
    pose.xrot[b] = to_matrix(quat);
    pose.com[b] = add(pos, rotate(pose.xrot[b], lanes_of(body.ipos)));
    // The hinge turns about its own axis: the axis is the same before and after.
    if (body.dof >= 0 && body.parent >= 0) pose.hinge_axis[b] = rotate(pose.xrot[b], lanes_of(body.axis));
  }
  const std::size_t geoms = model.ant_geoms.size();
  pose.geom_pos.resize(geoms);
  pose.geom_axis.resize(geoms);
  for (std::size_t g = 0; g < geoms; ++g) {
    const AntGeom& geom = model.ant_geoms[g];
    const LMat3& r = pose.xrot[geom.body];
    pose.geom_pos[g] = add(pose.xpos[geom.body], rotate(r, lanes_of(geom.pos)));
    if (geom.shape == AntShape::capsule) pose.geom_axis[g] = rotate(r, lanes_of(geom.axis));
  }
}

}  // namespace

AntTree::AntTree(const SoaAntModel& model) : bodies(static_cast<int>(model.bodies.size())) {
  // The dofs of a path from `deepest` up: hinges (index 6 on) until the torso's.
  const auto path_from = [&](int deepest) {
    DofPath path;
    int j = deepest;
    for (; j >= 6; j = dof_parent[j]) path.hinges[path.hinge_count++] = j;
    path.torso = j + 1;
    return path;
  };
  std::array<int, kMaxBodies> last_dof{};
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    if (body.parent < 0) {  // the free joint's six dofs, in a row
      for (int k = 0; k < 6; ++k) dof_parent[k] = k - 1;
      last_dof[b] = 5;
    } else {
      dof_parent[body.dof] = last_dof[body.parent];
      last_dof[b] = body.dof;
    }
    moving[b] = path_from(last_dof[b]);
  }
  for (int k = 0; k < kDofs; ++k) {
    above[k] = path_from(dof_parent[k]);
    alone[k].hinges[0] = k;
    alone[k].hinge_count = 1;
  }
}

namespace {

// The smooth dynamics of the lanes' ants in their poses.
void compute_smooth(const SoaAntModel& model, const AntTree& tree, const Lanes* qvel, const Lanes* ctrl,
                    DynamicsLanes& s) {
  const DynamicsLanes& pose = s;
  const int bodies = tree.bodies;
  s.point = pose.xpos[0];
  const L3& p = s.point;

  // Motions of the dofs about p: the free joint's translations along the
  // world axes, its rotations about the torso's axes, each hinge about its axis.
  for (int k = 0; k < 3; ++k) {
    s.cdof[k] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    s.cdof[k][3 + k] = 1.0;
    const L3 axis = column(pose.xrot[0], k);
    s.cdof[3 + k] = spatial(axis, cross(axis, sub(p, pose.xpos[0])));
  }
  for (int b = 1; b < bodies; ++b) {
    const int dof = model.bodies[b].dof;
    if (dof < 0) continue;
    const L3& axis = pose.hinge_axis[b];
    s.cdof[dof] = spatial(axis, cross(axis, sub(p, pose.hinge_anchor[b])));
  }

  // Each body's inertia about p, and the composites (its subtree's).
  std::array<Inertia, kMaxBodies> own, composite;
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    own[b] = body_inertia(body, pose.xrot[b], sub(pose.com[b], p));
    composite[b] = own[b];
  }
  for (int b = bodies - 1; b > 0; --b) composite[model.bodies[b].parent].include(composite[b]);

  // M(i, j) = cdof_j . (composite(body of i) cdof_i), j on i's path to the root
  // (the other entries stay 0 from the construction).
  for (int i = 0; i < kDofs; ++i) {
    const LSpatial force = composite[model.dof_body[i]].times(s.cdof[i]);
    for (int j = i; j >= 0; j = tree.dof_parent[j]) {
      const Lanes value = dot6(s.cdof[j], force);
      s.mass[i * kDofs + j] = value;
      s.mass[j * kDofs + i] = value;
    }
    s.mass[i * kDofs + i] += model.armature[i];
  }

  // Recursive Newton-Euler at zero acceleration: the bias forces, gravity
  // as the world's upward acceleration. The free joint's translations are
  // fixed in the world (their cdof does not turn); every other dof turns
  // with the velocity it is carried by.
  std::array<LSpatial, kMaxBodies> acceleration, body_force;
  const LSpatial zero = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    LSpatial v, a;
    if (body.parent < 0) {
      v = zero;
      a = spatial(L3{0.0, 0.0, 0.0}, lanes_of(scale(model.gravity, -1.0)));
      for (int k = 0; k < 3; ++k) v = add6(v, scaled(s.cdof[k], qvel[k]));
      LSpatial turning = zero;
      for (int k = 3; k < 6; ++k) turning = add6(turning, scaled(cross_motion(v, s.cdof[k]), qvel[k]));
      for (int k = 3; k < 6; ++k) v = add6(v, scaled(s.cdof[k], qvel[k]));
      a = add6(a, turning);
    } else {
      v = s.velocity[body.parent];
      a = acceleration[body.parent];
      if (body.dof >= 0) {
        a = add6(a, scaled(cross_motion(v, s.cdof[body.dof]), qvel[body.dof]));
        v = add6(v, scaled(s.cdof[body.dof], qvel[body.dof]));
      }
    }
    s.velocity[b] = v;
    acceleration[b] = a;
    body_force[b] = add6(own[b].times(a), cross_force(v, own[b].times(v)));
  }
  for (int b = bodies - 1; b > 0; --b) body_force[model.bodies[b].parent] = add6(body_force[model.bodies[b].parent], body_force[b]);

  for (int i = 0; i < kDofs; ++i)
    s.force[i] = -dot6(s.cdof[i], body_force[model.dof_body[i]]) - model.damping[i] * qvel[i];
  for (std::size_t u = 0; u < model.motors.size(); ++u) {
    const Motor& motor = model.motors[u];
    const Lanes force = each_lane([&](int l) {
      const double control =
          motor.ctrl_limited ? std::clamp(ctrl[u][l], motor.ctrl_lower, motor.ctrl_upper) : ctrl[u][l];
      const double force = motor.gain * control;
      return motor.force_limited ? std::clamp(force, motor.force_lower, motor.force_upper) : force;
    });
    s.force[motor.dof] += motor.gear * force;
  }
}

}  // namespace

void compute_dynamics(const SoaAntModel& model, const AntTree& tree, int count, double* const qpos[],
                      const double* const qvel[], const double* const ctrl[], DynamicsLanes& lanes) {
  const int controls = static_cast<int>(model.motors.size());
  Lanes positions[kPositions], velocities[kDofs], controls_in[kMaxMotors];
  for (int l = 0; l < kLanes; ++l) {
    const int ant = l < count ? l : 0;
    for (int k = 0; k < kPositions; ++k) positions[k][l] = qpos[ant][k];
    for (int k = 0; k < kDofs; ++k) velocities[k][l] = qvel[ant][k];
    for (int k = 0; k < controls; ++k) controls_in[k][l] = ctrl[ant][k];
  }
  compute_pose(model, positions, lanes);
  compute_smooth(model, tree, velocities, controls_in, lanes);
  for (int l = 0; l < count; ++l)
    for (int k = 3; k < 7; ++k) qpos[l][k] = positions[k][l];
}

void copy_lane(const DynamicsLanes& lanes, int lane, AntPose& pose, AntSmooth& smooth) {
  const auto vec3 = [lane](const DynamicsLanes::L3& v) { return Vec3{v[0][lane], v[1][lane], v[2][lane]}; };
  pose.torso = vec3(lanes.xpos[0]);
  pose.geom_pos.resize(lanes.geom_pos.size());
  pose.geom_axis.resize(lanes.geom_axis.size());
  for (std::size_t g = 0; g < lanes.geom_pos.size(); ++g) {
    pose.geom_pos[g] = vec3(lanes.geom_pos[g]);
    pose.geom_axis[g] = vec3(lanes.geom_axis[g]);
  }
  smooth.point = vec3(lanes.point);
  for (int k = 0; k < kDofs; ++k)
    for (int c = 0; c < 6; ++c) smooth.cdof[k][c] = lanes.cdof[k][c][lane];
}

void smooth_acceleration(const AntTree& tree, const DynamicsLanes& lanes, int lane, double* qacc) {
  DofMatrix factor;
  double force[kDofs];
  for (std::size_t k = 0; k < factor.size(); ++k) factor[k] = lanes.mass[k][lane];
  for (int k = 0; k < kDofs; ++k) force[k] = lanes.force[k][lane];
  tree_factor(tree, factor);
  tree_solve(tree, factor, force, qacc);
}

void point_jacobian(const AntTree& tree, const AntSmooth& smooth, int body, const Vec3& world_point, double* jacobian) {
  std::fill(jacobian, jacobian + 3 * kDofs, 0.0);
  const Vec3 arm = sub(world_point, smooth.point);
  const auto column = [&](int j) {
    const Spatial& c = smooth.cdof[j];
    const Vec3 v = add(linear(c), cross(angular(c), arm));
    for (int k = 0; k < 3; ++k) jacobian[k * kDofs + j] = v[k];
  };
  const DofPath& path = tree.moving[body];
  for_hinges(path, column);
  for_torso(path.torso, column);
}

// Featherstone's LTDL: row k's entries are dof k's ancestors, whose own
// ancestors are the rest of k's path, so the elimination stays on the tree.
template <class T>
void tree_factor(const AntTree& tree, std::array<T, kDofs * kDofs>& a) {
  for (int k = kDofs - 1; k >= 0; --k) {
    T* row_k = &a[k * kDofs];
    const DofPath& up = tree.above[k];
    const T inverse_pivot = 1 / row_k[k];
    for (int p = 0; p < up.hinge_count; ++p) {
      const int i = up.hinges[p];
      T* row_i = &a[i * kDofs];
      const T ratio = row_k[i] * inverse_pivot;
      row_i[i] -= ratio * row_k[i];
      for (int q = p + 1; q < up.hinge_count; ++q) row_i[up.hinges[q]] -= ratio * row_k[up.hinges[q]];
      for_torso(up.torso, [&](int j) { row_i[j] -= ratio * row_k[j]; });
      row_k[i] = ratio;
    }
    for (int i = up.torso - 1; i >= 0; --i) {
      T* row_i = &a[i * kDofs];
      const T ratio = row_k[i] * inverse_pivot;
      for (int j = 0; j <= i; ++j) row_i[j] -= ratio * row_k[j];
      row_k[i] = ratio;
    }
  }
}

template <class T>
void tree_solve(const AntTree& tree, const std::array<T, kDofs * kDofs>& f, const T* b, T* x) {
  std::copy_n(b, kDofs, x);
  for (int k = kDofs - 1; k >= 0; --k) {  // x = L'^-1 b
    const T* row_k = &f[k * kDofs];
    const DofPath& up = tree.above[k];
    const T xk = x[k];
    for_hinges(up, [&](int i) { x[i] -= row_k[i] * xk; });
    for_torso(up.torso, [&](int j) { x[j] -= row_k[j] * xk; });
  }
  for (int k = 0; k < kDofs; ++k) x[k] /= f[k * kDofs + k];
  for (int k = 0; k < kDofs; ++k) {  // x = L^-1 x
    const T* row_k = &f[k * kDofs];
    const DofPath& up = tree.above[k];
    T sum = x[k];
    for_hinges(up, [&](int i) { sum -= row_k[i] * x[i]; });
    for_torso(up.torso, [&](int j) { sum -= row_k[j] * x[j]; });
    x[k] = sum;
  }
}

template <class T>
void tree_multiply(const AntTree& tree, const std::array<T, kDofs * kDofs>& a, const T* x, T* result) {
  for (int k = 0; k < kDofs; ++k) result[k] = a[k * kDofs + k] * x[k];
  for (int k = 0; k < kDofs; ++k) {
    const T* row_k = &a[k * kDofs];
    const DofPath& up = tree.above[k];
    const T xk = x[k];
    T sum = 0.0;
    const auto term = [&](int i) {
      sum += row_k[i] * x[i];
      result[i] += row_k[i] * xk;
    };
    for_hinges(up, term);
    for_torso(up.torso, term);
    result[k] += sum;
  }
}

template void tree_factor(const AntTree&, DofMatrix&);
template void tree_factor(const AntTree&, std::array<Lanes, kDofs * kDofs>&);
template void tree_solve(const AntTree&, const DofMatrix&, const double*, double*);
template void tree_solve(const AntTree&, const std::array<Lanes, kDofs * kDofs>&, const Lanes*, Lanes*);
template void tree_multiply(const AntTree&, const DofMatrix&, const double*, double*);
template void tree_multiply(const AntTree&, const std::array<Lanes, kDofs * kDofs>&, const Lanes*, Lanes*);

}  // namespace serene::antmaze::soa
