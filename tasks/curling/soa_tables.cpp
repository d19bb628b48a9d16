#include "tasks/curling/soa_tables.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/curling/curling_spec.hpp"
#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_bodies.hpp"
#include "tasks/curling/soa_islands.hpp"
#include "tasks/curling/soa_math.hpp"
#include "tasks/curling/soa_position_correction.hpp"
#include "tasks/curling/soa_step_state.hpp"
#include "tasks/curling/soa_time_of_impact.hpp"
#include "tasks/curling/soa_touches.hpp"
#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling {

namespace {

using soa::Table;

// Coriolis and centrifugal torques on the arm, damping on the ball (Box2D's 1/(1 + h c)).
void free_motion(Table& t, const soa::ArmPose& pose, const soa::ArmMass& m) {
  const double h = soa::kStep;
  const double g = soa::kLinkMass[1] * soa::kJointSpacing * soa::kLink1Centre * pose.sin_q1;
  const double c0 = -g * (2 * t.v.dq[0] * t.v.dq[1] + t.v.dq[1] * t.v.dq[1]), c1 = g * t.v.dq[0] * t.v.dq[0];
  t.v.dq[0] -= h * (m.i00 * c0 + m.i01 * c1);
  t.v.dq[1] -= h * (m.i01 * c0 + m.i11 * c1);
  t.v.vx *= 1.0 / (1.0 + h * kBallLinearDamping);
  t.v.vy *= 1.0 / (1.0 + h * kBallLinearDamping);
  t.v.spin *= 1.0 / (1.0 + h * kBallAngularDamping);
}

void move_positions(Table& t) {
  const double h = soa::kStep;
  t.q[0] += h * t.v.dq[0];
  t.q[1] += h * t.v.dq[1];
  t.bx += h * t.v.vx;
  t.by += h * t.v.vy;
}

bool outside_limits(const double* q) {
  return q[0] < soa::kLimits[0].lower || q[0] > soa::kLimits[0].upper || q[1] < soa::kLimits[1].lower ||
         q[1] > soa::kLimits[1].upper;
}

bool same_state(const Table& a, const Table& b) {
  using soa::same_bits;
  return same_bits(a.q[0], b.q[0]) && same_bits(a.q[1], b.q[1]) && same_bits(a.v.dq[0], b.v.dq[0]) &&
         same_bits(a.v.dq[1], b.v.dq[1]) && same_bits(a.bx, b.bx) && same_bits(a.by, b.by) &&
         same_bits(a.v.vx, b.v.vx) && same_bits(a.v.vy, b.v.vy) && same_bits(a.v.spin, b.v.spin);
}

}  // namespace

SoaTables::SoaTables(std::size_t count)
    : q0_(count), q1_(count), dq0_(count), dq1_(count), ball_x_(count), ball_y_(count), ball_vx_(count),
      ball_vy_(count), ball_spin_(count), knock0_(count), knock1_(count) {
  warm_.assign(count * soa::kWarmBlockSize, 0.0);
  warm_used_.assign(count, 0);
  settled_.assign(count, 0);
  settled_motor_.assign(2 * count, 0.0);
  pose_cache_.assign(count * soa::kPoseCacheSize, NAN);
  reset();
}

void SoaTables::reset() {
  SoaTableState start;
  start.ball_x = kBallStartX;
  start.ball_y = kBallStartY;
  for (std::size_t i = 0; i < size(); ++i) set_state(i, start);
}

SoaTableState SoaTables::state(std::size_t i) const {
  SoaTableState s;
  s.angle[0] = q0_[i];
  s.angle[1] = q1_[i];
  s.speed[0] = dq0_[i];
  s.speed[1] = dq1_[i];
  s.ball_x = ball_x_[i];
  s.ball_y = ball_y_[i];
  s.ball_vx = ball_vx_[i];
  s.ball_vy = ball_vy_[i];
  s.ball_spin = ball_spin_[i];
  return s;
}

void SoaTables::set_state(std::size_t i, const SoaTableState& s) {
  q0_[i] = s.angle[0];
  q1_[i] = s.angle[1];
  dq0_[i] = s.speed[0];
  dq1_[i] = s.speed[1];
  ball_x_[i] = s.ball_x;
  ball_y_[i] = s.ball_y;
  ball_vx_[i] = s.ball_vx;
  ball_vy_[i] = s.ball_vy;
  ball_spin_[i] = s.ball_spin;
  knock0_[i] = knock1_[i] = 0.0;
  std::fill(&warm_[i * soa::kWarmBlockSize], &warm_[(i + 1) * soa::kWarmBlockSize], 0.0);
  warm_used_[i] = 0;
  settled_[i] = 0;
}

void SoaTables::observe(std::size_t i, double* observation) const {
  observation[0] = static_cast<float>(static_cast<float>(ball_x_[i]) + (-kTableCentre));
  observation[1] = static_cast<float>(static_cast<float>(ball_y_[i]) + (-kTableCentre));
  observation[2] = q0_[i];
  observation[3] = q1_[i];
  observation[4] = dq0_[i] + knock0_[i];
  observation[5] = dq1_[i] + knock1_[i];
}

void SoaTables::step(std::size_t i, const double* actions) {
  // A settled table, given the motor speeds it settled under, would step to
  // itself again (a controller's actions do not change when its observation
  // does not).
  const double motor[2] = {motor_speed(actions[0]), motor_speed(actions[1])};
  double* const settled_motor = &settled_motor_[2 * i];
  if (settled_[i] && soa::same_bits(motor[0], settled_motor[0]) && soa::same_bits(motor[1], settled_motor[1])) return;
  Table t{{q0_[i], q1_[i]}, {{dq0_[i], dq1_[i]}, ball_vx_[i], ball_vy_[i], ball_spin_[i]}, ball_x_[i], ball_y_[i]};
  const Table start = t;
  double* const pose_cache = &pose_cache_[i * soa::kPoseCacheSize];
  const soa::ArmPose pose = soa::cached_arm_pose(t.q[0], t.q[1], pose_cache);
  const soa::ArmMass m = soa::arm_mass(pose.cos_q1);

  free_motion(t, pose, m);
  double ball_link_separations[2];
  const soa::Touches touches = soa::find_touches(pose, t.bx, t.by, ball_link_separations);
  // This table's impulses of last step warm-start this step's rows; only the
  // entries a step wrote are nonzero, and warm_used_ says which.
  double* const kept = &warm_[i * soa::kWarmBlockSize];
  soa::WarmStart store(kept, warm_used_[i]);
  soa::solve_velocities(t, m, pose, motor, touches, kept, store);
  const bool warm_changed = store.finish();
  move_positions(t);
  if (touches.slots != 0 || outside_limits(t.q)) soa::correct_positions(t, touches.slots, pose_cache);
  const double knock_before[2] = {knock0_[i], knock1_[i]};
  double knock[2];
  soa::solve_time_of_impact(t, start, ball_link_separations, pose_cache, knock);

  knock0_[i] = knock[0];
  knock1_[i] = knock[1];
  settled_motor[0] = motor[0];
  settled_motor[1] = motor[1];
  settled_[i] = !warm_changed && soa::same_bits(knock[0], knock_before[0]) && soa::same_bits(knock[1], knock_before[1]) &&
                same_state(t, start);
  q0_[i] = t.q[0];
  q1_[i] = t.q[1];
  dq0_[i] = t.v.dq[0];
  dq1_[i] = t.v.dq[1];
  ball_x_[i] = t.bx;
  ball_y_[i] = t.by;
  ball_vx_[i] = t.v.vx;
  ball_vy_[i] = t.v.vy;
  ball_spin_[i] = t.v.spin;
}

}  // namespace serene::curling
