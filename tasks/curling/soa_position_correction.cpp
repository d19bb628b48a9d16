#include "tasks/curling/soa_position_correction.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_collide.hpp"
#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling::soa {

namespace {

// Each joint at or past its limit pushed back inside it by up to
// kMaxAngularCorrection; true if no joint's error exceeded one angular slop
// (Box2D's test).
bool correct_limits(const ArmMass& m, double* q) {
  bool limits_ok = true;
  for (int k = 0; k < 2; ++k) {
    double C = 0;
    if (q[k] <= kLimits[k].lower) C = std::clamp(q[k] - kLimits[k].lower + kAngularSlop, -kMaxAngularCorrection, 0.0);
    if (q[k] >= kLimits[k].upper) C = std::clamp(q[k] - kLimits[k].upper - kAngularSlop, 0.0, kMaxAngularCorrection);
    limits_ok = limits_ok && std::abs(C) <= kAngularSlop;
    if (C == 0.0) continue;
    const double ikk = k == 0 ? m.i00 : m.i11;
    const double lambda = -C / ikk;
    q[0] += (k == 0 ? m.i00 : m.i01) * lambda;
    q[1] += (k == 0 ? m.i01 : m.i11) * lambda;
  }
  return limits_ok;
}

}  // namespace

void correct_positions(Table& t, unsigned manifolds, double* pose_cache) {
  for (int iteration = 0; iteration < kMaxPositionIterations; ++iteration) {
    const ArmPose pose = cached_arm_pose(t.q[0], t.q[1], pose_cache);
    const ArmMass m = arm_mass(pose.cos_q1);
    double deepest = 0.0;
    auto push = [&](const Contact& c, const double* jq, double ball_weight) {
      deepest = std::min(deepest, c.s);
      const double C = std::clamp(kBaumgarte * (c.s + kSlop), -kMaxCorrection, 0.0);
      const double wq0 = m.i00 * jq[0] + m.i01 * jq[1], wq1 = m.i01 * jq[0] + m.i11 * jq[1];
      const double k = jq[0] * wq0 + jq[1] * wq1 + ball_weight * kInvBallMass;
      if (C == 0.0 || k == 0.0) return;
      const double lambda = -C / k;
      t.q[0] += wq0 * lambda;
      t.q[1] += wq1 * lambda;
      t.bx += ball_weight * c.nx * lambda * kInvBallMass;
      t.by += ball_weight * c.ny * lambda * kInvBallMass;
    };
    // The contacts in slot order: ball-wall, ball-link, then link 1's corners, wall by wall.
    Corners corners;
    if (manifolds >> kCornerSlot != 0) corners = link1_corners(pose);
    for (unsigned bits = manifolds; bits != 0; bits &= bits - 1) {
      const int slot = __builtin_ctz(bits);
      if (slot < kBallLinkSlot) {
        const double none[2] = {0, 0};
        const Contact c = ball_wall_contact(slot - kBallWallSlot, t.bx, t.by);
        if (c.s < 0) push(c, none, 1.0);
        continue;
      }
      const int link = slot < kCornerSlot ? slot - kBallLinkSlot : 1;
      const Contact c = slot < kCornerSlot
                            ? ball_link_contact(pose, link, t.bx, t.by)
                            : corner_wall_contact(corners, (slot - kCornerSlot) % 4, (slot - kCornerSlot) / 4);
      if (c.s >= 0) continue;
      double jq[2];
      point_jacobian(pose, link, c.px, c.py, c.nx, c.ny, jq);
      if (slot < kCornerSlot) {
        // The ball's side of the contact: its velocity minus the link point's.
        jq[0] = -jq[0];
        jq[1] = -jq[1];
        push(c, jq, 1.0);
      } else {
        push(c, jq, 0.0);
      }
    }
    const bool limits_ok = correct_limits(m, t.q);
    if (deepest >= -3 * kSlop && limits_ok) return;
  }
}

}  // namespace serene::curling::soa
