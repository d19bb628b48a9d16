#pragma once
// One ant episode at a time on its own mjData, reused from episode to episode
// (mj_resetData, never reallocated). Each thread owns one; the model is shared.
// Every call into MuJoCo throws MujocoError if MuJoCo meets a fatal error
// (mujoco_errors.hpp).
#include <mujoco/mujoco.h>

#include <memory>

#include "tasks/antmaze/ant_model.hpp"
#include "tasks/antmaze/reset_noise.hpp"

namespace serene::antmaze {

class AntSimulator {
 public:
  explicit AntSimulator(const AntModel& model);

  // The reference protocol: mj_resetData (qpos0, zero velocity, no warm
  // start), the reset noise if any, then mj_forward.
  void reset(const ResetNoise* noise);
  // qpos (15) then qvel (14), the torso's x, y mapped by to_bd.
  void observe(double* observation) const;
  // ctrl = actions (MuJoCo clamps them to [-1, 1]), then kFrameSkip mj_steps.
  void step(const double* actions);

  double torso_x() const { return data_->qpos[0]; }
  double torso_y() const { return data_->qpos[1]; }
  double torso_z() const { return data_->qpos[2]; }
  // Whether MuJoCo met a NaN, Inf or huge value in the state or the controls
  // since the reset. It then silently resets the state (or zeroes the
  // controls) and goes on, so the episode is meaningless.
  bool diverged() const;

 private:
  const mjModel* model_;
  std::unique_ptr<mjData, void (*)(mjData*)> data_;
};

}  // namespace serene::antmaze
