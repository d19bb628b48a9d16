#include "tasks/curling/soa_closed_forms.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/curling/arm_against_corner.hpp"
#include "tasks/curling/soa_contact_solver.hpp"

namespace serene::curling::soa {

bool joint_only(Table& t, const ArmMass& m, const double* motor, const DeferredCorners& deferred,
                WarmStart& store) {
  const double h = kStep, cap = kMaxMotorTorque * h;
  double target[2];
  int clamped[2] = {0, 0};  // -1 at the lower bound, +1 at the upper
  for (int k = 0; k < 2; ++k) {
    const double lo = -limit_closing_speed(t.q, k, 0), hi = limit_closing_speed(t.q, k, 1);
    target[k] = motor[k];
    if (motor[k] < lo) target[k] = lo, clamped[k] = -1;
    if (motor[k] > hi) target[k] = hi, clamped[k] = 1;
  }
  const double d0 = target[0] - t.v.dq[0], d1 = target[1] - t.v.dq[1];
  const double p[2] = {m.m00 * d0 + m.m01 * d1, m.m01 * d0 + m.m11 * d1};
  for (int k = 0; k < 2; ++k) {
    if (clamped[k] == 0 && std::abs(p[k]) > cap) return false;
    if (clamped[k] * p[k] > cap) return false;  // the limit would have to pull
  }
  if (!deferred.hold(target)) return false;
  // Impulses for warm starting: a limited joint's motor at full torque
  // towards its target, the limit taking the rest.
  for (int k = 0; k < 2; ++k) {
    const double motor_impulse = clamped[k] == 0 ? p[k] : clamped[k] * cap;
    store.keep(kMotorSlot + k, false, motor_impulse);
    for (int side = 0; side < 2; ++side) {
      if (!limit_row_near(t.q, k, side)) continue;
      const double sign = side == 0 ? 1.0 : -1.0;
      store.keep(kLimitSlot + 2 * k + side, false,
                 (p[k] - motor_impulse) * sign > 0 ? std::abs(p[k] - motor_impulse) : 0.0);
    }
  }
  t.v.dq[0] = target[0];
  t.v.dq[1] = target[1];
  return true;
}

bool one_corner(Table& t, const ArmMass& m, const double* motor, const CornerRows& corner, const double* warm,
                const DeferredCorners& deferred, WarmStart& store) {
  const ArmCornerRows rows{{m.i00, m.i01, m.i11},
                           {t.v.dq[0], t.v.dq[1]},
                           {motor[0], motor[1]},
                           kMaxMotorTorque * kStep,
                           {corner.jq_n[0], corner.jq_n[1]},
                           corner.target,
                           {corner.jq_t[0], corner.jq_t[1]},
                           kLinkWallFriction};
  const double last[4] = {warm[2 * kMotorSlot], warm[2 * (kMotorSlot + 1)], warm[2 * corner.slot],
                          warm[2 * corner.slot + 1]};
  ArmCornerSolution solution;
  if (!solve_arm_against_corner(rows, last, solution) || !deferred.hold(solution.speed)) return false;
  for (int k = 0; k < 2; ++k) store.keep(kMotorSlot + k, false, solution.motor_impulse[k]);
  store.keep(corner.slot, true, solution.tangent_impulse);
  store.keep(corner.slot, false, solution.normal_impulse);
  t.v.dq[0] = solution.speed[0];
  t.v.dq[1] = solution.speed[1];
  return true;
}

void ball_on_one_wall(Velocity& v, const Contact& c, double bx, double by, int slot, WarmStart& store) {
  const double rx = c.px - bx, ry = c.py - by, tx = -c.ny, ty = c.nx;
  const double arm_n = cross(rx, ry, c.nx, c.ny), arm_t = cross(rx, ry, tx, ty);
  const double approach = c.nx * v.vx + c.ny * v.vy + arm_n * v.spin;
  const double normal = std::max(0.0, (restitution_target(approach) - approach) /
                                          (kInvBallMass + arm_n * arm_n * kInvBallInertia));
  v.vx += c.nx * normal * kInvBallMass;
  v.vy += c.ny * normal * kInvBallMass;
  v.spin += arm_n * normal * kInvBallInertia;
  const double slip = tx * v.vx + ty * v.vy + arm_t * v.spin, bound = kBallWallFriction * normal;
  const double friction = std::clamp(-slip / (kInvBallMass + arm_t * arm_t * kInvBallInertia), -bound, bound);
  v.vx += tx * friction * kInvBallMass;
  v.vy += ty * friction * kInvBallMass;
  v.spin += arm_t * friction * kInvBallInertia;
  store.keep(slot, false, normal);
  store.keep(slot, true, friction);
}

}  // namespace serene::curling::soa
