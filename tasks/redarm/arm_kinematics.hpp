#pragma once
// Geometry and legality of one arm posture (docs/spec.md §2.3, tests/data/README.md).
#include <array>

#include "engine/math_mode.hpp"
#include "tasks/redarm/redarm_spec.hpp"

namespace serene::redarm {

enum class StopReason { none, speed, arena, wall, self };
const char* stop_reason_name(StopReason reason);

// The original's angle -> q -> angle round trip, applied before any geometry:
// q = a/(2 pi) + 0.5, a' = (2q - 1) pi. Also 2q - 1 is the observation.
inline double joint_observation(double angle) { return 2.0 * (angle / (2.0 * M_PI) + 0.5) - 1.0; }

// Joint points p_0 (the base) .. p_20 (the end effector) of a posture, and
// the joints' 2q - 1 they are built from (the posture's observation).
struct Posture {
  std::array<double, kPoints> x;
  std::array<double, kPoints> y;
  std::array<double, kJoints> observation;
  double end_x() const { return x[kJoints]; }
  double end_y() const { return y[kJoints]; }
};

// Math: the sines and cosines' (engine/math_mode.hpp).
template <class Math = ExactMath>
void forward_kinematics(const double* angles, Posture& out);

// Start angles: numpy.linspace(4 pi/20, pi/20, 20).
std::array<double, kJoints> start_angles();

// Tests of a tentative posture in the original's order: speed (end effector
// moved from (old_end_x, old_end_y) with the last joint at signed speed
// last_joint_speed), arena, walls, self-collision.
StopReason check_posture(const Posture& next, double old_end_x, double old_end_y, double last_joint_speed);

}  // namespace serene::redarm
