#pragma once
// The smooth dynamics of one ant in generalised coordinates (docs/tasks/antmaze.md,
// "The SoA backend"): forward kinematics of the fixed tree, the joint-space
// mass matrix by composite rigid bodies, the bias forces by recursive
// Newton-Euler, damping, armature and the motors; then M qacc_smooth = f.
// Spatial vectors are [angular; linear], world-aligned, about one point p per
// evaluation, the torso's origin (MuJoCo takes the ant's centre of mass: the
// same mechanics, another rounding).
#include <array>
#include <vector>

#include "tasks/antmaze/soa_ant_model.hpp"

namespace serene::antmaze::soa {

using Spatial = std::array<double, 6>;
using DofMatrix = std::array<double, kDofs * kDofs>;  // row-major

// What the tree tells of itself once: each dof's body and the dofs that move each body.
struct AntTree {
  explicit AntTree(const SoaAntModel& model);
  int bodies = 0;
  std::array<int, kDofs> dof_parent{};  // the previous dof on the path to the root, -1 at the root
  std::array<int, kMaxBodies> last_dof{};  // the deepest dof that moves the body
};

// Poses of one ant's bodies and geoms.
struct AntPose {
  std::array<Vec3, kMaxBodies> xpos{};
  std::array<Quat, kMaxBodies> xquat{};
  std::array<Mat3, kMaxBodies> xrot{};
  std::array<Vec3, kMaxBodies> com{};  // centres of mass
  std::array<Vec3, kMaxBodies> hinge_axis{}, hinge_anchor{};  // in the world
  std::vector<Vec3> geom_pos;
  std::vector<Mat3> geom_rot;
};

// Normalises the torso's quaternion in qpos (as MuJoCo's kinematics does), then the poses.
void compute_pose(const SoaAntModel& model, double* qpos, AntPose& pose);

// One evaluation's smooth dynamics.
struct AntSmooth {
  Vec3 point{};                          // p
  std::array<Spatial, kDofs> cdof{};     // each dof's motion about p
  std::array<Spatial, kMaxBodies> velocity{};  // each body's, about p
  DofMatrix mass{};                      // M, armature included
  DofMatrix mass_factor{};               // its Cholesky factor L (lower), M = L L^T
  std::array<double, kDofs> force{};     // f: motors, damping, minus bias (gravity, Coriolis)
  std::array<double, kDofs> qacc_smooth{};
};

void compute_smooth(const SoaAntModel& model, const AntTree& tree, const AntPose& pose, const double* qvel,
                    const double* ctrl, AntSmooth& smooth);

// The velocity Jacobian (3 x kDofs, row-major) of the point `world_point`
// fixed to ant body `body`.
void point_jacobian(const AntTree& tree, const AntSmooth& smooth, int body, const Vec3& world_point, double* jacobian);

// Dense Cholesky of an SPD kDofs matrix (lower factor) and its solve.
void cholesky(const DofMatrix& a, DofMatrix& factor);
void cholesky_solve(const DofMatrix& factor, const double* b, double* x);

}  // namespace serene::antmaze::soa
