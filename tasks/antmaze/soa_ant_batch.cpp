#include "tasks/antmaze/soa_ant_batch.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/soa_ant_math.hpp"

namespace serene::antmaze::soa {

namespace {

constexpr double kMaxValue = 1e10;  // MuJoCo's mjMAXVAL: a larger state is "bad"

bool bad(const double* values, int count) {
  for (int k = 0; k < count; ++k)
    if (!(std::fabs(values[k]) <= kMaxValue)) return true;
  return false;
}

// mj_integratePos: the free joint's position by its velocity, its
// quaternion by its body-frame angular velocity; the hinges linearly.
void integrate_positions(double* qpos, const double* qvel, double h) {
  for (int k = 0; k < 3; ++k) qpos[k] += h * qvel[k];
  Vec3 axis = {qvel[3], qvel[4], qvel[5]};
  const double angle = h * normalize(axis);
  Quat q = multiply({qpos[3], qpos[4], qpos[5], qpos[6]}, axis_angle(axis, angle));
  normalize(q);
  for (int k = 0; k < 4; ++k) qpos[3 + k] = q[k];
  for (int k = 6; k < kDofs; ++k) qpos[k + 1] += h * qvel[k];
}

}  // namespace

bool forward(const SoaAntModel& model, const AntTree& tree, double* qpos, const double* qvel, const double* ctrl,
             double* warm, double* qacc, ForwardScratch& s) {
  compute_pose(model, qpos, s.pose);
  compute_smooth(model, tree, s.pose, qvel, ctrl, s.smooth);
  collide(model, s.pose, s.contacts);
  build_rows(model, s.smooth, tree, qpos, qvel, s.contacts, s.rows);
  if (solve_constraints(tree, s.smooth, s.rows, warm, qacc, s.solver) < 0) return false;
  std::copy_n(qacc, kDofs, warm);
  return true;
}

bool rk4_step(const SoaAntModel& model, const AntTree& tree, double* qpos, double* qvel, const double* ctrl,
              double* warm, ForwardScratch& s) {
  if (bad(qpos, kPositions) || bad(qvel, kDofs)) return false;
  // The tableau: stage i starts from stage 0 moved by A(i) times stage i-1's rates.
  constexpr double kA[3] = {0.5, 0.5, 1.0};
  constexpr double kB[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  const double h = model.timestep;
  double stage_qpos[kPositions], velocities[4][kDofs], accelerations[4][kDofs];
  std::copy_n(qvel, kDofs, velocities[0]);
  if (!forward(model, tree, qpos, qvel, ctrl, warm, accelerations[0], s)) return false;
  if (bad(accelerations[0], kDofs)) return false;
  for (int i = 1; i < 4; ++i) {
    double move[kDofs];
    for (int k = 0; k < kDofs; ++k) move[k] = kA[i - 1] * velocities[i - 1][k];
    std::copy_n(qpos, kPositions, stage_qpos);
    integrate_positions(stage_qpos, move, h);
    for (int k = 0; k < kDofs; ++k) velocities[i][k] = qvel[k] + h * (kA[i - 1] * accelerations[i - 1][k]);
    if (!forward(model, tree, stage_qpos, velocities[i], ctrl, warm, accelerations[i], s)) return false;
  }
  double move[kDofs], rate[kDofs];
  for (int k = 0; k < kDofs; ++k) {
    move[k] = 0;
    rate[k] = 0;
    for (int j = 0; j < 4; ++j) {
      move[k] += kB[j] * velocities[j][k];
      rate[k] += kB[j] * accelerations[j][k];
    }
  }
  for (int k = 0; k < kDofs; ++k) qvel[k] += h * rate[k];
  integrate_positions(qpos, move, h);
  return !bad(qpos, kPositions) && !bad(qvel, kDofs);
}

SoaAntBatch::SoaAntBatch(std::shared_ptr<const SoaAntModel> model, std::size_t count, const ResetNoise* noise,
                         int frame_skip)
    : model_(std::move(model)),
      tree_(*model_),
      noise_(noise),
      frame_skip_(frame_skip),
      qpos_(count * kPositions),
      qvel_(count * kDofs),
      warm_(count * kDofs),
      diverged_(count, 0) {
  reset();
}

void SoaAntBatch::reset() {
  for (std::size_t i = 0; i < size(); ++i) {
    double qpos[kPositions], qvel[kDofs];
    for (int k = 0; k < kPositions; ++k) qpos[k] = model_->qpos0[k] + (noise_ ? noise_->qpos[k] : 0.0);
    for (int k = 0; k < kDofs; ++k) qvel[k] = noise_ ? noise_->qvel[k] : 0.0;
    set_state(i, qpos, qvel);
  }
}

void SoaAntBatch::set_state(std::size_t i, const double* qpos, const double* qvel) {
  double* q = &qpos_[i * kPositions];
  std::copy_n(qpos, kPositions, q);
  std::copy_n(qvel, kDofs, &qvel_[i * kDofs]);
  std::fill_n(&warm_[i * kDofs], kDofs, 0.0);
  // The reset's mj_forward normalises the quaternion the observation then shows.
  Quat root = {q[3], q[4], q[5], q[6]};
  normalize(root);
  std::copy(root.begin(), root.end(), q + 3);
  diverged_[i] = bad(q, kPositions) || bad(&qvel_[i * kDofs], kDofs);
}

void SoaAntBatch::observe(std::size_t i, double* observation) const {
  std::copy_n(&qpos_[i * kPositions], kPositions, observation);
  std::copy_n(&qvel_[i * kDofs], kDofs, observation + kPositions);
  observation[0] = to_bd(observation[0]);
  observation[1] = to_bd(observation[1]);
}

void SoaAntBatch::step(std::size_t i, const double* actions) {
  if (diverged_[i]) return;
  double* qpos = &qpos_[i * kPositions];
  double* qvel = &qvel_[i * kDofs];
  double* warm = &warm_[i * kDofs];
  for (int k = 0; k < frame_skip_; ++k)
    if (!rk4_step(*model_, tree_, qpos, qvel, actions, warm, scratch_)) {
      diverged_[i] = 1;
      return;
    }
}

}  // namespace serene::antmaze::soa
