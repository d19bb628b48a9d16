#include "tasks/curling/soa_islands.hpp"

#include <algorithm>

#include "tasks/curling/soa_closed_forms.hpp"
#include "tasks/curling/soa_contact_solver.hpp"
#include "tasks/curling/soa_rows.hpp"

namespace serene::curling::soa {

namespace {

// The sequential-impulse solve of the joints' rows (if `joints`) and of the
// touches in `slots`, deferred corners rejoining when needed.
void solve_rows(Table& t, const ArmMass& m, const ArmPose& pose, const double* motor, const Touches& touches,
                unsigned slots, bool joints, const DeferredCorners& deferred, const double* kept, WarmStart& store) {
  Solver solver;
  solver.mass = &m;
  if (joints) add_joint_rows(solver, t.q, motor, kept);
  for (int k = 0; k < touches.count; ++k) {
    const Touches::Touch& touch = touches.list[k];
    if (!(slots >> touch.slot & 1u) || (deferred.slots >> touch.slot & 1u)) continue;
    const Contact& c = touch.c;
    if (touch.body == Touches::kCorner) {
      add_corner(solver, corner_rows(pose, c, touch.slot), kept);
      continue;
    }
    const int link = touch.body == Touches::kWall ? -1 : touch.body;
    double jq_n[2], jb_n[3], jq_t[2], jb_t[3];
    ball_rows(pose, link, c, t.bx, t.by, c.nx, c.ny, jq_n, jb_n);
    ball_rows(pose, link, c, t.bx, t.by, -c.ny, c.nx, jq_t, jb_t);
    const double approach = jq_n[0] * t.v.dq[0] + jq_n[1] * t.v.dq[1] + c.nx * t.v.vx + c.ny * t.v.vy;
    add_contact(solver, jq_n, jb_n, jq_t, jb_t, link < 0 ? kBallWallFriction : kBallLinkFriction,
                restitution_target(approach), touch.slot, kept);
  }
  solver.solve(t.v);
  if (joints && !deferred.hold(t.v.dq)) {
    // A deferred corner would close its gap: its rows join, from impulse 0.
    const int first = solver.count;
    for (int k = 0; k < deferred.count; ++k) add_corner(solver, deferred.list[k], kept);
    solver.prepare(t.v, first);
    solver.iterate(t.v);
  }
  // A pinch (the ball squeezed between a link and a wall) may leave the
  // iterations short of convergence; the limits stay hard regardless.
  if (joints && touches.count > 0)
    for (int k = 0; k < 2; ++k)
      t.v.dq[k] = std::clamp(t.v.dq[k], -limit_closing_speed(t.q, k, 0), limit_closing_speed(t.q, k, 1));
  for (int r = 0; r < solver.count; ++r) {
    const Row& row = solver.rows[r];
    store.keep(row.slot, row.friction, row.impulse);
  }
}

bool one_bit(unsigned bits) { return bits != 0 && (bits & (bits - 1)) == 0; }

// The arm's island when the ball touches no link: the joints' closed form
// without a pressing corner, the one-corner closed form with one, else the sweeps.
void solve_arm_alone(Table& t, const ArmMass& m, const ArmPose& pose, const double* motor, const Touches& touches,
                     const DeferredCorners& deferred, const double* kept, WarmStart& store) {
  const unsigned corners = touches.slots & kCornerSlots, pressing = corners & ~deferred.slots;
  if (pressing == 0 && joint_only(t, m, motor, deferred, store)) return;
  if (one_bit(pressing) && !any_limit_row_near(t.q)) {
    const Touches::Touch& touch = touches.at(__builtin_ctz(pressing));
    if (one_corner(t, m, motor, corner_rows(pose, touch.c, touch.slot), kept, deferred, store)) return;
  }
  solve_rows(t, m, pose, motor, touches, corners, true, deferred, kept, store);
}

// The ball's island when it touches no link: nothing, one wall in closed
// form, or the sweeps for a ball in a corner of the table.
void solve_ball_alone(Table& t, const ArmMass& m, const ArmPose& pose, const Touches& touches,
                      const DeferredCorners& deferred, const double* kept, WarmStart& store) {
  const unsigned walls = touches.slots & kBallWallSlots;
  if (walls == 0) return;
  if (one_bit(walls)) {
    const Touches::Touch& touch = touches.at(__builtin_ctz(walls));
    ball_on_one_wall(t.v, touch.c, t.bx, t.by, touch.slot, store);
    return;
  }
  solve_rows(t, m, pose, nullptr, touches, walls, false, deferred, kept, store);
}

}  // namespace

void solve_velocities(Table& t, const ArmMass& m, const ArmPose& pose, const double* motor, const Touches& touches,
                      const double* kept, WarmStart& store) {
  DeferredCorners deferred;
  for (int k = 0; k < touches.count; ++k) {
    const Touches::Touch& touch = touches.list[k];
    const bool open_gap = touch.c.s + kSlop > 0;
    if (touch.body != Touches::kCorner || !open_gap || kept[2 * touch.slot] != 0.0 || kept[2 * touch.slot + 1] != 0.0)
      continue;
    deferred.list[deferred.count++] = corner_rows(pose, touch.c, touch.slot);
    deferred.slots |= 1u << touch.slot;
  }
  if (touches.slots & kBallLinkSlots) {
    solve_rows(t, m, pose, motor, touches, touches.slots, true, deferred, kept, store);
  } else {
    solve_arm_alone(t, m, pose, motor, touches, deferred, kept, store);
    solve_ball_alone(t, m, pose, touches, deferred, kept, store);
  }
}

}  // namespace serene::curling::soa
