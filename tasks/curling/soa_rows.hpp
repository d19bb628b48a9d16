#pragma once
// The constraint rows of this scene, built for the contact solver: the
// motors and the limits near enough to bind, the ball's contacts with a link
// or a wall, and link 1's corners against a wall.
#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_collide.hpp"
#include "tasks/curling/soa_contact_solver.hpp"
#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling::soa {

// The motor rows, then the rows of the limits near enough to bind, warm
// started from the table's block `warm`.
inline void add_joint_rows(Solver& solver, const double* q, const double* motor, const double* warm) {
  const double h = kStep;
  for (int k = 0; k < 2; ++k) {
    const double jq[2] = {k == 0 ? 1.0 : 0.0, k == 0 ? 0.0 : 1.0}, none[3] = {0, 0, 0};
    Row& row = solver.add(jq, none, kMotorSlot + k);
    row.target = motor[k];
    row.hi = kMaxMotorTorque * h;
    row.lo = -row.hi;
    row.impulse = std::clamp(warm[2 * row.slot], row.lo, row.hi);
  }
  for (int k = 0; k < 2; ++k)
    for (int side = 0; side < 2; ++side) {
      if (!limit_row_near(q, k, side)) continue;
      const double sign = side == 0 ? 1.0 : -1.0;
      const double jq[2] = {k == 0 ? sign : 0.0, k == 0 ? 0.0 : sign}, none[3] = {0, 0, 0};
      Row& row = solver.add(jq, none, kLimitSlot + 2 * k + side);
      row.target = -limit_closing_speed(q, k, side);
      row.lo = 0;
      row.hi = HUGE_VAL;
      row.impulse = warm[2 * row.slot];
    }
}

// The Jacobian of the ball's contact with link `link` (-1: a wall) along
// (dx, dy) at the contact point: ball velocity minus the link point's.
inline void ball_rows(const ArmPose& pose, int link, const Contact& c, double bx, double by, double dx, double dy,
                      double* jq, double* jb) {
  if (link >= 0) {
    point_jacobian(pose, link, c.px, c.py, dx, dy, jq);
    jq[0] = -jq[0];
    jq[1] = -jq[1];
  } else {
    jq[0] = jq[1] = 0;
  }
  jb[0] = dx;
  jb[1] = dy;
  jb[2] = cross(c.px - bx, c.py - by, dx, dy);
}

// The rows of a link 1 corner against a wall, before they join a solve.
struct CornerRows {
  double jq_n[2], jq_t[2];  // normal and tangent Jacobians (the arm's only)
  double target;            // of the normal row
  int slot;
};

inline CornerRows corner_rows(const ArmPose& pose, const Contact& c, int slot) {
  CornerRows corner;
  point_jacobian(pose, 1, c.px, c.py, c.nx, c.ny, corner.jq_n);
  point_jacobian(pose, 1, c.px, c.py, -c.ny, c.nx, corner.jq_t);
  // Restitution 0; a corner may close its gap to one slop deep (where
  // Box2D's position correction leaves it), no more.
  corner.target = -std::max(c.s + kSlop, 0.0) / kStep;
  corner.slot = slot;
  return corner;
}

// A link 1 corner's wall contact: the link's friction, no restitution.
inline void add_corner(Solver& solver, const CornerRows& corner, const double* warm) {
  const double none[3] = {0, 0, 0};
  add_contact(solver, corner.jq_n, none, corner.jq_t, none, kLinkWallFriction, corner.target, corner.slot, warm);
}

// The link 1 corners near a wall with their gap open and no impulse last
// step: their rows stay out of the solve unless the solved joint speeds
// would close a gap past one slop. Otherwise each normal row's J dq >= target
// holds, its impulse would stay 0, and the solve is cheaper without it. Most
// are the second corner of a link end pressed against a wall.
struct DeferredCorners {
  CornerRows list[3 * 4];
  int count = 0;
  unsigned slots = 0;  // bit `slot` for each
  // Whether joint speeds dq leave every deferred corner's gap open.
  bool hold(const double* dq) const {
    for (int k = 0; k < count; ++k)
      if (!(list[k].jq_n[0] * dq[0] + list[k].jq_n[1] * dq[1] >= list[k].target)) return false;
    return true;
  }
};

}  // namespace serene::curling::soa
