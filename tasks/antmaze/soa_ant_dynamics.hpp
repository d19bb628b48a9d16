#pragma once
// The smooth dynamics of one ant in generalised coordinates (docs/tasks/antmaze.md,
// "The SoA backend"): forward kinematics of the fixed tree, the joint-space
// mass matrix by composite rigid bodies, the bias forces by recursive
// Newton-Euler, damping, armature and the motors: M and the force f of
// M qacc = f + J' force. M factors on the tree's own sparsity (every dof
// couples only with the dofs on its path to the root), and so does M + J' D J
// of the constraint solve, whose rows each move one body.
// Spatial vectors are [angular; linear], world-aligned, about one point p per
// evaluation, the torso's origin (MuJoCo takes the ant's centre of mass: the
// same mechanics, another rounding).
#include <array>
#include <vector>

#include "tasks/antmaze/soa_ant_model.hpp"

namespace serene::antmaze::soa {

using Spatial = std::array<double, 6>;
using DofMatrix = std::array<double, kDofs * kDofs>;  // row-major

// Dofs on one path towards the root: some hinge dofs, the deepest first, and
// the torso's first `torso` dofs (0 .. torso - 1, which are contiguous, so
// the loops over them are plain).
struct DofPath {
  std::array<int, kDofs> hinges{};
  int hinge_count = 0;
  int torso = 0;
};

// f(j) for the torso dofs j = 0 .. torso - 1 of a path: unrolled for the
// whole torso, as every hinge's path has it.
template <class F>
inline void for_torso(int torso, const F& f) {
  if (torso == 6) {
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) f(j);
  } else {
    for (int j = 0; j < torso; ++j) f(j);
  }
}

// What the tree tells of itself once.
struct AntTree {
  explicit AntTree(const SoaAntModel& model);
  int bodies = 0;
  std::array<int, kDofs> dof_parent{};   // the previous dof on the path to the root, -1 at the root
  std::array<DofPath, kMaxBodies> moving{};  // the dofs that move body b
  std::array<DofPath, kDofs> above{};    // dof k's ancestors
  std::array<DofPath, kDofs> alone{};    // hinge dof k by itself
};

// Poses of one ant's bodies and geoms.
struct AntPose {
  std::array<Vec3, kMaxBodies> xpos{};
  std::array<Quat, kMaxBodies> xquat{};
  std::array<Mat3, kMaxBodies> xrot{};
  std::array<Vec3, kMaxBodies> com{};  // centres of mass
  std::array<Vec3, kMaxBodies> hinge_axis{}, hinge_anchor{};  // in the world
  std::vector<Vec3> geom_pos;
  std::vector<Vec3> geom_axis;  // capsules' axes
};

// Normalises the torso's quaternion in qpos (as MuJoCo's kinematics does), then the poses.
void compute_pose(const SoaAntModel& model, double* qpos, AntPose& pose);

// One evaluation's smooth dynamics.
struct AntSmooth {
  Vec3 point{};                          // p
  std::array<Spatial, kDofs> cdof{};     // each dof's motion about p
  std::array<Spatial, kMaxBodies> velocity{};  // each body's, about p
  DofMatrix mass{};                      // M, armature included
  std::array<double, kDofs> force{};     // f: motors, damping, minus bias (gravity, Coriolis)
};

void compute_smooth(const SoaAntModel& model, const AntTree& tree, const AntPose& pose, const double* qvel,
                    const double* ctrl, AntSmooth& smooth);

// The velocity Jacobian (3 x kDofs, row-major) of the point `world_point`
// fixed to ant body `body`.
void point_jacobian(const AntTree& tree, const AntSmooth& smooth, int body, const Vec3& world_point, double* jacobian);

// The unconstrained acceleration M^-1 f (MuJoCo's qacc_smooth).
void smooth_acceleration(const AntTree& tree, const AntSmooth& smooth, double* qacc);

// A = L' D L in place for an SPD matrix with the tree's sparsity (L unit
// lower triangular in the strict lower part, D on the diagonal), its solve,
// and the product A x, each touching only the tree's entries.
void tree_factor(const AntTree& tree, DofMatrix& a);
void tree_solve(const AntTree& tree, const DofMatrix& factor, const double* b, double* x);
void tree_multiply(const AntTree& tree, const DofMatrix& a, const double* x, double* result);

}  // namespace serene::antmaze::soa
