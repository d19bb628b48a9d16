#include "tasks/antmaze/soa_ant_dynamics.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

Vec3 angular(const Spatial& s) { return {s[0], s[1], s[2]}; }
Vec3 linear(const Spatial& s) { return {s[3], s[4], s[5]}; }
Spatial spatial(const Vec3& a, const Vec3& l) { return {a[0], a[1], a[2], l[0], l[1], l[2]}; }
Spatial add6(const Spatial& a, const Spatial& b) {
  Spatial r;
  for (int k = 0; k < 6; ++k) r[k] = a[k] + b[k];
  return r;
}
Spatial scaled(const Spatial& a, double s) {
  Spatial r;
  for (int k = 0; k < 6; ++k) r[k] = a[k] * s;
  return r;
}
double dot6(const Spatial& a, const Spatial& b) {
  double s = 0;
  for (int k = 0; k < 6; ++k) s += a[k] * b[k];
  return s;
}
// v x m for motions, v x* f for forces.
Spatial cross_motion(const Spatial& v, const Spatial& m) {
  const Vec3 w = angular(v);
  return spatial(cross(w, angular(m)), add(cross(w, linear(m)), cross(linear(v), angular(m))));
}
Spatial cross_force(const Spatial& v, const Spatial& f) {
  const Vec3 w = angular(v);
  return spatial(add(cross(w, angular(f)), cross(linear(v), linear(f))), cross(w, linear(f)));
}

// A rigid body's inertia about p: the rotational part (symmetric, 6 numbers
// xx yy zz xy xz yz), the first moment h = m (c - p), the mass.
struct Inertia {
  std::array<double, 6> rotational{};
  Vec3 moment{};
  double mass = 0;
  void include(const Inertia& o) {
    for (int k = 0; k < 6; ++k) rotational[k] += o.rotational[k];
    for (int k = 0; k < 3; ++k) moment[k] += o.moment[k];
    mass += o.mass;
  }
  Spatial times(const Spatial& v) const {
    const Vec3 w = angular(v), l = linear(v);
    const auto& i = rotational;
    const Vec3 iw = {i[0] * w[0] + i[3] * w[1] + i[4] * w[2], i[3] * w[0] + i[1] * w[1] + i[5] * w[2],
                     i[4] * w[0] + i[5] * w[1] + i[2] * w[2]};
    return spatial(soa::add(iw, cross(moment, l)), sub(scale(l, mass), cross(moment, w)));
  }
};

Inertia body_inertia(const AntBody& body, const Mat3& principal, const Vec3& offset) {
  Inertia inertia;
  inertia.mass = body.mass;
  inertia.moment = scale(offset, body.mass);
  // R diag(I) R^T, then the parallel-axis term m (|r|^2 E - r r^T).
  const Mat3& r = principal;
  const auto entry = [&](int a, int b) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += r[3 * a + k] * body.inertia[k] * r[3 * b + k];
    return s;
  };
  const double rr = dot(offset, offset), m = body.mass;
  const Vec3& o = offset;
  inertia.rotational = {entry(0, 0) + m * (rr - o[0] * o[0]), entry(1, 1) + m * (rr - o[1] * o[1]),
                        entry(2, 2) + m * (rr - o[2] * o[2]), entry(0, 1) - m * o[0] * o[1],
                        entry(0, 2) - m * o[0] * o[2],        entry(1, 2) - m * o[1] * o[2]};
  return inertia;
}

}  // namespace

AntTree::AntTree(const SoaAntModel& model) : bodies(static_cast<int>(model.bodies.size())) {
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    const int above = body.parent < 0 ? -1 : last_dof[body.parent];
    if (body.parent < 0) {  // the free joint's six dofs, in a row
      for (int k = 0; k < 6; ++k) dof_parent[k] = k - 1;
      last_dof[b] = 5;
    } else if (body.dof >= 0) {
      dof_parent[body.dof] = above;
      last_dof[b] = body.dof;
    } else {
      last_dof[b] = above;
    }
  }
}

void compute_pose(const SoaAntModel& model, double* qpos, AntPose& pose) {
  Quat root = {qpos[3], qpos[4], qpos[5], qpos[6]};
  normalize(root);
  for (int k = 0; k < 4; ++k) qpos[3 + k] = root[k];
  const int bodies = static_cast<int>(model.bodies.size());
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    Vec3 pos;
    Quat quat;
    if (body.parent < 0) {
      pos = {qpos[0], qpos[1], qpos[2]};
      quat = root;
    } else {
      pos = add(pose.xpos[body.parent], rotate(pose.xrot[body.parent], body.pos));
      quat = multiply(pose.xquat[body.parent], body.quat);
      if (body.dof >= 0) {
        const Mat3 frame = to_matrix(quat);
        const Vec3 anchor = add(pos, rotate(frame, body.anchor));
        pose.hinge_axis[b] = rotate(frame, body.axis);
        pose.hinge_anchor[b] = anchor;
        const int q = body.qpos;
        quat = multiply(quat, axis_angle(body.axis, qpos[q] - model.qpos0[q]));
        pos = add(pos, sub(sub(anchor, pos), rotate(to_matrix(quat), body.anchor)));
      }
    }
    normalize(quat);
    pose.xpos[b] = pos;
    pose.xquat[b] = quat;
    pose.xrot[b] = to_matrix(quat);
    pose.com[b] = add(pos, rotate(pose.xrot[b], body.ipos));
  }
  const std::size_t geoms = model.ant_geoms.size();
  pose.geom_pos.resize(geoms);
  pose.geom_rot.resize(geoms);
  for (std::size_t g = 0; g < geoms; ++g) {
    const AntGeom& geom = model.ant_geoms[g];
    pose.geom_pos[g] = add(pose.xpos[geom.body], rotate(pose.xrot[geom.body], geom.pos));
    pose.geom_rot[g] = to_matrix(multiply(pose.xquat[geom.body], geom.quat));
  }
}

void compute_smooth(const SoaAntModel& model, const AntTree& tree, const AntPose& pose, const double* qvel,
                    const double* ctrl, AntSmooth& s) {
  const int bodies = tree.bodies;
  s.point = pose.xpos[0];
  const Vec3& p = s.point;

  // Motions of the dofs about p: the free joint's translations along the
  // world axes, its rotations about the torso's axes, each hinge about its axis.
  for (int k = 0; k < 3; ++k) {
    s.cdof[k] = {0, 0, 0, 0, 0, 0};
    s.cdof[k][3 + k] = 1;
    const Vec3 axis = column(pose.xrot[0], k);
    s.cdof[3 + k] = spatial(axis, cross(axis, sub(p, pose.xpos[0])));
  }
  for (int b = 1; b < bodies; ++b) {
    const int dof = model.bodies[b].dof;
    if (dof < 0) continue;
    const Vec3& axis = pose.hinge_axis[b];
    s.cdof[dof] = spatial(axis, cross(axis, sub(p, pose.hinge_anchor[b])));
  }

  // Each body's inertia about p, and the composites (its subtree's).
  std::array<Inertia, kMaxBodies> own, composite;
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    own[b] = body_inertia(body, to_matrix(multiply(pose.xquat[b], body.iquat)), sub(pose.com[b], p));
    composite[b] = own[b];
  }
  for (int b = bodies - 1; b > 0; --b) composite[model.bodies[b].parent].include(composite[b]);

  // M(i, j) = cdof_j . (composite(body of i) cdof_i), j on i's path to the root.
  s.mass.fill(0);
  for (int i = 0; i < kDofs; ++i) {
    const Spatial force = composite[model.dof_body[i]].times(s.cdof[i]);
    for (int j = i; j >= 0; j = tree.dof_parent[j]) {
      const double value = dot6(s.cdof[j], force);
      s.mass[i * kDofs + j] = value;
      s.mass[j * kDofs + i] = value;
    }
    s.mass[i * kDofs + i] += model.armature[i];
  }

  // Recursive Newton-Euler at zero acceleration: the bias forces, gravity
  // as the world's upward acceleration. The free joint's translations are
  // fixed in the world (their cdof does not turn); every other dof turns
  // with the velocity it is carried by.
  std::array<Spatial, kMaxBodies> acceleration, body_force;
  for (int b = 0; b < bodies; ++b) {
    const AntBody& body = model.bodies[b];
    Spatial v, a;
    if (body.parent < 0) {
      v = {0, 0, 0, 0, 0, 0};
      a = spatial({0, 0, 0}, scale(model.gravity, -1));
      for (int k = 0; k < 3; ++k) v = add6(v, scaled(s.cdof[k], qvel[k]));
      Spatial turning = {0, 0, 0, 0, 0, 0};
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
    const double control = motor.ctrl_limited ? std::clamp(ctrl[u], motor.ctrl_lower, motor.ctrl_upper) : ctrl[u];
    double force = motor.gain * control;
    if (motor.force_limited) force = std::clamp(force, motor.force_lower, motor.force_upper);
    s.force[motor.dof] += motor.gear * force;
  }
  cholesky(s.mass, s.mass_factor);
  cholesky_solve(s.mass_factor, s.force.data(), s.qacc_smooth.data());
}

void point_jacobian(const AntTree& tree, const AntSmooth& smooth, int body, const Vec3& world_point, double* jacobian) {
  std::fill(jacobian, jacobian + 3 * kDofs, 0.0);
  const Vec3 arm = sub(world_point, smooth.point);
  for (int j = tree.last_dof[body]; j >= 0; j = tree.dof_parent[j]) {
    const Spatial& c = smooth.cdof[j];
    const Vec3 v = add(linear(c), cross(angular(c), arm));
    for (int k = 0; k < 3; ++k) jacobian[k * kDofs + j] = v[k];
  }
}

void cholesky(const DofMatrix& a, DofMatrix& l) {
  for (int i = 0; i < kDofs; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = a[i * kDofs + j];
      for (int k = 0; k < j; ++k) sum -= l[i * kDofs + k] * l[j * kDofs + k];
      l[i * kDofs + j] = i == j ? std::sqrt(std::max(sum, kMinValue)) : sum / l[j * kDofs + j];
    }
    for (int j = i + 1; j < kDofs; ++j) l[i * kDofs + j] = 0;
  }
}

void cholesky_solve(const DofMatrix& l, const double* b, double* x) {
  std::array<double, kDofs> y;
  for (int i = 0; i < kDofs; ++i) {
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= l[i * kDofs + k] * y[k];
    y[i] = sum / l[i * kDofs + i];
  }
  for (int i = kDofs - 1; i >= 0; --i) {
    double sum = y[i];
    for (int k = i + 1; k < kDofs; ++k) sum -= l[k * kDofs + i] * x[k];
    x[i] = sum / l[i * kDofs + i];
  }
}

}  // namespace serene::antmaze::soa
