#pragma once
// Structure-of-arrays state of a tile of arms stepped in lockstep.
#include <cstddef>
#include <vector>

#include "engine/math_mode.hpp"
#include "tasks/redarm/arm_kinematics.hpp"

namespace serene::redarm {

class ArmBatch {
 public:
  // `math`: the kinematics' sines and cosines.
  explicit ArmBatch(std::size_t count, MathMode math = MathMode::exact);

  std::size_t size() const { return steps_.size(); }
  // Every arm back at the start spiral, at rest, running.
  void reset();
  // Observation of arm i (kJoints values): 2q - 1 of each joint.
  void observe(std::size_t i, double* observation) const;
  // The next env step of arm i under joint accelerations `actions`: two
  // sub-steps; the first illegal one stops the arm.
  void step(std::size_t i, const double* actions);

  bool running(std::size_t i) const { return stop_reason_[i] == StopReason::none; }
  // A stopped arm moves no more: it leaves the lockstep.
  bool settled(std::size_t i) const { return !running(i); }
  // The env step (1-based) that stopped arm i, -1 while it runs.
  int stop_step(std::size_t i) const { return running(i) ? -1 : steps_[i]; }
  StopReason stop_reason(std::size_t i) const { return stop_reason_[i]; }
  double end_x(std::size_t i) const { return end_x_[i]; }
  double end_y(std::size_t i) const { return end_y_[i]; }
  const double* angles(std::size_t i) const { return &angle_[i * kJoints]; }

 private:
  template <class Math>
  void reset_with();
  template <class Math>
  void step_with(std::size_t i, const double* actions);

  MathMode math_;
  std::vector<double> angle_;     // N x kJoints
  std::vector<double> velocity_;  // N x kJoints
  std::vector<double> observation_;  // N x kJoints: of the angles, kept from their posture
  std::vector<double> end_x_, end_y_;
  std::vector<int> steps_;           // env steps taken, a stopping one included
  std::vector<StopReason> stop_reason_;
};

}  // namespace serene::redarm
