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

#include "tasks/antmaze/soa_ant_lanes.hpp"
#include "tasks/antmaze/soa_ant_math.hpp"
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

// f(j) for the torso dofs j = 0 .. torso - 1 of a path, and for its hinge dofs, deepest first.
template <class F>
inline void for_torso(int torso, const F& f) {
  for (int j = 0; j < torso; ++j) f(j);
}
template <class F>
inline void for_hinges(const DofPath& path, const F& f) {
  for (int p = 0; p < path.hinge_count; ++p) f(path.hinges[p]);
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

// The kinematics and smooth dynamics of kLanes ants at once, lane by lane.
struct DynamicsLanes {
  using L3 = Vec3Of<Lanes>;
  // Poses of the bodies and geoms.
  std::array<L3, kMaxBodies> xpos{};
  std::array<QuatOf<Lanes>, kMaxBodies> xquat{};
  std::array<Mat3Of<Lanes>, kMaxBodies> xrot{};
  std::array<L3, kMaxBodies> com{};  // centres of mass
  std::array<L3, kMaxBodies> hinge_axis{}, hinge_anchor{};  // in the world
  std::vector<L3> geom_pos;
  std::vector<L3> geom_axis;  // capsules' axes
  // The smooth dynamics.
  L3 point{};                                                // p
  std::array<std::array<Lanes, 6>, kDofs> cdof{};            // each dof's motion about p
  std::array<std::array<Lanes, 6>, kMaxBodies> velocity{};   // each body's, about p
  std::array<Lanes, kDofs * kDofs> mass{};                   // M, armature included
  std::array<Lanes, kDofs> force{};                          // f: motors, damping, minus bias (gravity, Coriolis)
};

// What the narrow phase reads of one ant's pose, and the rows of its smooth
// dynamics (copy_lane); the solve reads M and f from the lanes.
struct AntPose {
  Vec3 torso{};
  std::vector<Vec3> geom_pos, geom_axis;
};
struct AntSmooth {
  Vec3 point{};
  std::array<Spatial, kDofs> cdof{};
};

// The dynamics of kLanes ants, lane l the ant of qpos[l], qvel[l], ctrl[l]:
// each lane's numbers are those of the ant alone (soa_ant_lanes.hpp).
// Normalises each qpos's torso quaternion in place (as MuJoCo's kinematics
// does); `count` (1 .. kLanes) lanes hold ants, the others repeat lane 0 and
// write nothing back.
void compute_dynamics(const SoaAntModel& model, const AntTree& tree, int count, double* const qpos[],
                      const double* const qvel[], const double* const ctrl[], DynamicsLanes& lanes);
// Lane l of the group, for the narrow phase and the rows.
void copy_lane(const DynamicsLanes& lanes, int lane, AntPose& pose, AntSmooth& smooth);

// The velocity Jacobian (3 x kDofs, row-major) of the point `world_point`
// fixed to ant body `body`.
void point_jacobian(const AntTree& tree, const AntSmooth& smooth, int body, const Vec3& world_point, double* jacobian);

// The unconstrained acceleration M^-1 f (MuJoCo's qacc_smooth) of lane l.
void smooth_acceleration(const AntTree& tree, const DynamicsLanes& lanes, int lane, double* qacc);

// A = L' D L in place for an SPD matrix with the tree's sparsity (L unit
// lower triangular in the strict lower part, D on the diagonal), its solve,
// and the product A x, each touching only the tree's entries (the lower
// triangle's: A is symmetric). For one ant (T = double) or for lanes of ants.
template <class T>
void tree_factor(const AntTree& tree, std::array<T, kDofs * kDofs>& a);
template <class T>
void tree_solve(const AntTree& tree, const std::array<T, kDofs * kDofs>& factor, const T* b, T* x);
template <class T>
void tree_multiply(const AntTree& tree, const std::array<T, kDofs * kDofs>& a, const T* x, T* result);

}  // namespace serene::antmaze::soa
