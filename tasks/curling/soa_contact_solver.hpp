#pragma once
// The SoA physics' sequential-impulse solver: constraint rows in the arm's
// joint speeds and the ball's velocity, warm started and swept Gauss-Seidel
// style, with exact steps on the active set (soa_active_set.hpp) between
// sweeps.
#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_active_set.hpp"
#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_bodies.hpp"
#include "tasks/curling/soa_step_state.hpp"
#include "tasks/curling/soa_tuning.hpp"

namespace serene::curling::soa {

// One constraint row: J v driven to `target`, the accumulated impulse kept
// in [lo, hi] (friction rows: within mu times the impulse of the normal row
// that follows them).
struct Row {
  double jq[2];
  double jb[3];
  double wq[2];  // M^-1 jq: joint-speed change per unit impulse
  double wb[3];  // the same for the ball's velocity and spin
  double mass;
  double target;
  // mass J and mass target, for the sweep's shorter form of the same update
  // (set once the target is known, by Solver::prepare).
  double mj[5];
  double bias;
  double lo, hi;
  double mu;
  double impulse;
  int slot;
  bool friction;
  // Which velocities the row sees: motors, limits and link-wall corners only
  // the arm's, ball-wall contacts only the ball's. The sweep skips the rest,
  // which shortens its chain of dependent additions.
  enum Reach { arm_and_ball, arm_only, ball_only } reach;
};

// The motors, the limits, and a friction and a normal row for each contact.
inline constexpr int kMaxRows = 2 + 4 + 2 * (4 + 2 + 3 * 4);

struct Solver {
  Row rows[kMaxRows];
  int count = 0;
  const ArmMass* mass = nullptr;

  Row& add(const double* jq, const double* jb, int slot) {
    Row& r = rows[count++];
    r.target = r.lo = r.hi = r.mu = r.impulse = 0.0;
    r.friction = false;
    r.jq[0] = jq[0];
    r.jq[1] = jq[1];
    r.jb[0] = jb[0];
    r.jb[1] = jb[1];
    r.jb[2] = jb[2];
    r.wq[0] = mass->i00 * jq[0] + mass->i01 * jq[1];
    r.wq[1] = mass->i01 * jq[0] + mass->i11 * jq[1];
    r.wb[0] = jb[0] * kInvBallMass;
    r.wb[1] = jb[1] * kInvBallMass;
    r.wb[2] = jb[2] * kInvBallInertia;
    const double k = jq[0] * r.wq[0] + jq[1] * r.wq[1] + jb[0] * r.wb[0] + jb[1] * r.wb[1] + jb[2] * r.wb[2];
    r.mass = 1.0 / k;
    const bool no_arm = jq[0] == 0.0 && jq[1] == 0.0, no_ball = jb[0] == 0.0 && jb[1] == 0.0 && jb[2] == 0.0;
    r.reach = no_ball ? Row::arm_only : (no_arm ? Row::ball_only : Row::arm_and_ball);
    r.slot = slot;
    return r;
  }

  static double velocity(const Row& r, const Velocity& v) {
    return r.jq[0] * v.dq[0] + r.jq[1] * v.dq[1] + r.jb[0] * v.vx + r.jb[1] * v.vy + r.jb[2] * v.spin;
  }
  static void apply(const Row& r, double impulse, Velocity& v) {
    v.dq[0] += r.wq[0] * impulse;
    v.dq[1] += r.wq[1] * impulse;
    v.vx += r.wb[0] * impulse;
    v.vy += r.wb[1] * impulse;
    v.spin += r.wb[2] * impulse;
  }

  // The impulse that would make the row hold at velocities u, before its
  // bounds: impulse + mass (target - J u). A sweep's rows wait on each other
  // through u, so the parts that do not depend on u are summed first, the
  // products with u in pairs, and the row skips the velocities it does not see.
  static double unclamped_impulse(const Row& r, const Velocity& u) {
    const double start = r.impulse + r.bias;
    if (r.reach == Row::arm_only) return start - (r.mj[0] * u.dq[0] + r.mj[1] * u.dq[1]);
    const double ball = (r.mj[2] * u.vx + r.mj[3] * u.vy) + r.mj[4] * u.spin;
    if (r.reach == Row::ball_only) return start - ball;
    return start - ((r.mj[0] * u.dq[0] + r.mj[1] * u.dq[1]) + ball);
  }

  // One Gauss-Seidel sweep over the rows; returns the largest impulse change.
  double sweep(Velocity& v) {
    Velocity u = v;  // a local copy stays in registers: v might alias the rows
    double largest = 0.0;
    for (int r = 0; r < count; ++r) {
      Row& row = rows[r];
      if (row.friction) row.hi = row.mu * rows[r + 1].impulse, row.lo = -row.hi;
      const double accumulated = std::clamp(unclamped_impulse(row, u), row.lo, row.hi);
      const double change = accumulated - row.impulse;
      if (row.reach != Row::ball_only) {
        u.dq[0] += row.wq[0] * change;
        u.dq[1] += row.wq[1] * change;
      }
      if (row.reach != Row::arm_only) {
        u.vx += row.wb[0] * change;
        u.vy += row.wb[1] * change;
        u.spin += row.wb[2] * change;
      }
      row.impulse = accumulated;
      largest = std::max(largest, std::abs(change));
    }
    v = u;
    return largest;
  }

  // Whether a sweep from v would leave every impulse within kConverged of
  // where it is, right after a kept exact step (which leaves the friction
  // rows' bounds at their normals' impulses, as a sweep would set them).
  // Each row's change is taken from the same velocities, so the rows do not
  // wait on one another as a sweep's do.
  bool converged(const Velocity& v) const {
    for (int r = 0; r < count; ++r) {
      const Row& row = rows[r];
      if (!(std::abs(std::clamp(unclamped_impulse(row, v), row.lo, row.hi) - row.impulse) < kConverged)) return false;
    }
    return true;
  }

  // Rows from `first` on: the mass folded into their Jacobian and target,
  // and their warm-start impulse applied.
  void prepare(Velocity& v, int first) {
    for (int r = first; r < count; ++r) {
      Row& row = rows[r];
      row.mj[0] = row.mass * row.jq[0], row.mj[1] = row.mass * row.jq[1];
      row.mj[2] = row.mass * row.jb[0], row.mj[3] = row.mass * row.jb[1], row.mj[4] = row.mass * row.jb[2];
      row.bias = row.mass * row.target;
      apply(row, row.impulse, v);
    }
  }

  // All rows prepared, then iterated.
  void solve(Velocity& v) {
    prepare(v, 0);
    iterate(v);
  }

  // Sweeps, with exact active-set steps after the sweeps of
  // kActiveSetSweeps, until no impulse moves or kSolverIterations.
  void iterate(Velocity& v) {
    for (int iteration = 0; iteration < kSolverIterations; ++iteration) {
      // Resting and pinned contacts start from last step's impulses and
      // converge at once: stop when no impulse moves any more.
      if (sweep(v) < kConverged) return;
      if ((kActiveSetSweeps >> iteration & 1u) && active_set_step(*this, v) && converged(v)) return;
    }
  }
};

// Box2D's restitution: a normal row's target when it approaches at `approach`.
inline double restitution_target(double approach) {
  return approach < -kRestitutionThreshold ? -kBallContactRestitution * approach : 0.0;
}

// A contact as a friction row then a normal row (Box2D's order), their
// impulses warm started from the table's block `warm`. The normal row's
// target carries restitution or, for a speculative contact, the gap.
inline void add_contact(Solver& solver, const double* jq_n, const double* jb_n, const double* jq_t,
                        const double* jb_t, double mu, double target, int slot, const double* warm) {
  Row& tangent = solver.add(jq_t, jb_t, slot);
  tangent.friction = true;
  tangent.mu = mu;
  tangent.impulse = warm[2 * slot + 1];
  Row& normal = solver.add(jq_n, jb_n, slot);
  normal.lo = 0;
  normal.hi = HUGE_VAL;
  normal.target = target;
  normal.impulse = warm[2 * slot];
}

}  // namespace serene::curling::soa
