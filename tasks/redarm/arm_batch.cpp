#include "tasks/redarm/arm_batch.hpp"

#include <algorithm>

namespace serene::redarm {

ArmBatch::ArmBatch(std::size_t count, MathMode math)
    : math_(math),
      angle_(count * kJoints),
      velocity_(count * kJoints),
      observation_(count * kJoints),
      end_x_(count),
      end_y_(count),
      steps_(count),
      stop_reason_(count) {
  reset();
}

void ArmBatch::reset() { math_ == MathMode::fast ? reset_with<FastMath>() : reset_with<ExactMath>(); }

template <class Math>
void ArmBatch::reset_with() {
  const auto start = start_angles();
  Posture posture;
  forward_kinematics<Math>(start.data(), posture);
  for (std::size_t i = 0; i < size(); ++i) {
    std::copy(start.begin(), start.end(), &angle_[i * kJoints]);
    std::copy(posture.observation.begin(), posture.observation.end(), &observation_[i * kJoints]);
    end_x_[i] = posture.end_x();
    end_y_[i] = posture.end_y();
  }
  std::fill(velocity_.begin(), velocity_.end(), 0.0);
  std::fill(steps_.begin(), steps_.end(), 0);
  std::fill(stop_reason_.begin(), stop_reason_.end(), StopReason::none);
}

void ArmBatch::observe(std::size_t i, double* observation) const {
  std::copy_n(&observation_[i * kJoints], kJoints, observation);
}

void ArmBatch::step(std::size_t i, const double* actions) {
  math_ == MathMode::fast ? step_with<FastMath>(i, actions) : step_with<ExactMath>(i, actions);
}

template <class Math>
void ArmBatch::step_with(std::size_t i, const double* actions) {
  ++steps_[i];
  constexpr double dt2 = kDt * kDt;
  double* angle = &angle_[i * kJoints];
  double* velocity = &velocity_[i * kJoints];
  double next[kJoints];
  Posture posture;
  for (int sub = 0; sub < kSubSteps; ++sub) {
    for (int j = 0; j < kJoints; ++j) next[j] = actions[j] / 2 * dt2 + velocity[j] * kDt + angle[j];
    forward_kinematics<Math>(next, posture);
    const StopReason reason = check_posture(posture, end_x_[i], end_y_[i], velocity[kJoints - 1]);
    if (reason != StopReason::none) {
      stop_reason_[i] = reason;
      return;
    }
    for (int j = 0; j < kJoints; ++j) {
      velocity[j] = (next[j] - angle[j]) / kDt;
      angle[j] = next[j];
    }
    end_x_[i] = posture.end_x();
    end_y_[i] = posture.end_y();
  }
  // Both sub-steps legal: the observation is that of the last posture's angles.
  std::copy(posture.observation.begin(), posture.observation.end(), &observation_[i * kJoints]);
}

}  // namespace serene::redarm
