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
  Quat q = multiply(Quat{qpos[3], qpos[4], qpos[5], qpos[6]}, axis_angle(axis, angle));
  normalize(q);
  for (int k = 0; k < 4; ++k) qpos[3 + k] = q[k];
  for (int k = 6; k < kDofs; ++k) qpos[k + 1] += h * qvel[k];
}

}  // namespace

void forward(const SoaAntModel& model, const AntTree& tree, AntInGroup* ants, int count, double* const qacc[],
             ForwardScratch& s) {
  if (count == 0) return;
  double* qpos[kLanes] = {};
  const double* qvel[kLanes] = {};
  const double* ctrl[kLanes] = {};
  for (int l = 0; l < count; ++l) {
    qpos[l] = ants[l].qpos;
    qvel[l] = ants[l].qvel;
    ctrl[l] = ants[l].ctrl;
  }
  compute_dynamics(model, tree, count, qpos, qvel, ctrl, s.lanes);
  const double* warm[kLanes] = {};
  for (int l = 0; l < count; ++l) {
    copy_lane(s.lanes, l, s.pose, s.smooth);
    collide(model, s.pose, s.contacts);
    build_rows(model, s.smooth, tree, ants[l].qpos, ants[l].qvel, s.contacts, s.rows[l]);
    warm[l] = ants[l].warm;
  }
  int iterations[kLanes];
  solve_constraints(tree, s.lanes, count, s.rows, warm, qacc, iterations, s.solver);
  for (int l = 0; l < count; ++l) {
    if (iterations[l] < 0) {
      ants[l].ok = false;
      continue;
    }
    std::copy_n(qacc[l], kDofs, ants[l].warm);
  }
}

bool forward(const SoaAntModel& model, const AntTree& tree, double* qpos, const double* qvel, const double* ctrl,
             double* warm, double* qacc, ForwardScratch& scratch) {
  double velocity[kDofs];
  std::copy_n(qvel, kDofs, velocity);
  AntInGroup ant{qpos, velocity, ctrl, warm};
  forward(model, tree, &ant, 1, &qacc, scratch);
  return ant.ok;
}

void rk4_step(const SoaAntModel& model, const AntTree& tree, AntInGroup* ants, int count, ForwardScratch& s) {
  // The tableau: stage i starts from stage 0 moved by A(i) times stage i-1's rates.
  constexpr double kA[3] = {0.5, 0.5, 1.0};
  constexpr double kB[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  const double h = model.timestep;
  double stage_qpos[kLanes][kPositions], velocities[kLanes][4][kDofs], accelerations[kLanes][4][kDofs];
  // The stage's forward on the ants still sound, packed into the first lanes.
  const auto forward_stage = [&](int stage) {
    AntInGroup live[kLanes];
    double* qacc[kLanes] = {};
    int index[kLanes] = {}, n = 0;
    for (int l = 0; l < count; ++l) {
      if (!ants[l].ok) continue;
      live[n] = ants[l];
      live[n].qvel = velocities[l][stage];
      if (stage > 0) live[n].qpos = stage_qpos[l];
      qacc[n] = accelerations[l][stage];
      index[n++] = l;
    }
    forward(model, tree, live, n, qacc, s);
    for (int k = 0; k < n; ++k) ants[index[k]].ok = live[k].ok;
  };
  for (int l = 0; l < count; ++l) {
    AntInGroup& ant = ants[l];
    ant.ok = ant.ok && !bad(ant.qpos, kPositions) && !bad(ant.qvel, kDofs);
    std::copy_n(ant.qvel, kDofs, velocities[l][0]);
  }
  forward_stage(0);
  for (int l = 0; l < count; ++l) ants[l].ok = ants[l].ok && !bad(accelerations[l][0], kDofs);
  for (int i = 1; i < 4; ++i) {
    for (int l = 0; l < count; ++l) {
      if (!ants[l].ok) continue;
      double move[kDofs];
      for (int k = 0; k < kDofs; ++k) move[k] = kA[i - 1] * velocities[l][i - 1][k];
      std::copy_n(ants[l].qpos, kPositions, stage_qpos[l]);
      integrate_positions(stage_qpos[l], move, h);
      for (int k = 0; k < kDofs; ++k)
        velocities[l][i][k] = ants[l].qvel[k] + h * (kA[i - 1] * accelerations[l][i - 1][k]);
    }
    forward_stage(i);
  }
  for (int l = 0; l < count; ++l) {
    AntInGroup& ant = ants[l];
    if (!ant.ok) continue;
    double move[kDofs], rate[kDofs];
    for (int k = 0; k < kDofs; ++k) {
      move[k] = 0;
      rate[k] = 0;
      for (int j = 0; j < 4; ++j) {
        move[k] += kB[j] * velocities[l][j][k];
        rate[k] += kB[j] * accelerations[l][j][k];
      }
    }
    for (int k = 0; k < kDofs; ++k) ant.qvel[k] += h * rate[k];
    integrate_positions(ant.qpos, move, h);
    ant.ok = !bad(ant.qpos, kPositions) && !bad(ant.qvel, kDofs);
  }
}

bool rk4_step(const SoaAntModel& model, const AntTree& tree, double* qpos, double* qvel, const double* ctrl,
              double* warm, ForwardScratch& scratch) {
  AntInGroup ant{qpos, qvel, ctrl, warm};
  rk4_step(model, tree, &ant, 1, scratch);
  return ant.ok;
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

void SoaAntBatch::step(std::size_t i, const double* actions) { step_together(&i, 1, actions); }

void SoaAntBatch::step_together(const std::size_t* ants, std::size_t count, const double* actions) {
  const std::size_t motors = model_->motors.size();
  for (std::size_t first = 0; first < count; first += kLanes) {
    AntInGroup group[kLanes];
    std::size_t members[kLanes];
    int n = 0;
    for (std::size_t k = first; k < std::min(count, first + kLanes); ++k) {
      const std::size_t i = ants[k];
      if (diverged_[i]) continue;
      group[n] = {&qpos_[i * kPositions], &qvel_[i * kDofs], actions + k * motors, &warm_[i * kDofs]};
      members[n++] = i;
    }
    for (int step = 0; step < frame_skip_; ++step) rk4_step(*model_, tree_, group, n, scratch_);
    for (int k = 0; k < n; ++k) diverged_[members[k]] = !group[k].ok;
  }
}

}  // namespace serene::antmaze::soa
