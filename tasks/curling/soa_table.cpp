#include "tasks/curling/soa_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "tasks/curling/arm_against_corner.hpp"
#include "tasks/curling/curling_spec.hpp"

namespace serene::curling {

namespace {

// Box2D 2.4.1's tuning (b2_common.h), the parts that shape the outcome.
constexpr double kSlop = 0.005;                       // b2_linearSlop
constexpr double kSkin = 2 * kSlop;                   // b2_polygonRadius: every box is this much larger
constexpr double kBaumgarte = 0.2;                    // b2_baumgarte
constexpr double kMaxCorrection = 0.2;                // b2_maxLinearCorrection
constexpr double kRestitutionThreshold = 1.0;         // b2_velocityThreshold, m/s of approach
constexpr double kAngularSlop = 2.0 / 180.0 * M_PI;   // b2_angularSlop
constexpr double kMaxAngularCorrection = 8.0 / 180.0 * M_PI;
// b2TimeOfImpact stops a bullet where the cores are total radius - 3 slops
// apart, within a quarter slop.
constexpr double kImpactSeparation = -3 * kSlop;
constexpr double kImpactTolerance = 0.25 * kSlop;
// Joint space removes the joints' own rows, which is what needed Box2D's
// 100 iterations. At most 20 sweeps; the exact active-set steps below make
// the solve converge in 2.5 on average (sweeps alone took 8).
constexpr int kSolverIterations = 20;
constexpr int kImpactIterations = 10;
// An iteration whose largest impulse change is below this (N s; the ball's
// momentum at 1.4 mm/s) ends the solve: resting and pinched contacts start
// from last step's impulses and stop after one or two iterations.
constexpr double kConverged = 1e-4;
// After which sweeps (bit k: sweep k, from 0) the solver tries an exact
// step on the active set: after the first, which has found the active set
// of most pinches, and once more after the third.
constexpr unsigned kActiveSetSweeps = 0b101;
constexpr int kMaxPositionIterations = 8;
constexpr int kMaxImpactsPerStep = 4;
constexpr int kMaxAdvancementSteps = 30;
// A link 1 corner moves at most 1.951 |dq0| + 0.902 |dq1| < 2.9 m/s at motor
// speeds, 0.048 m a step: wall contacts within this distance are speculative.
constexpr double kLinkSpeculativeMargin = 0.06;

const double kStep = kTimeStep;
constexpr double kBallR = kBallRadius;
constexpr double kHalfWidth = kLinkHalfWidth;
constexpr double kBaseX = kTableCentre, kBaseY = 0.0;  // joint 0, the bottom wall's centre
constexpr double kJointSpacing = kJoint1Y;             // joint 0 to joint 1 along link 0
const double kLink0Centre = kLink0CentreY;             // along link 0 from joint 0
const double kLink1Centre = static_cast<double>(kLink1CentreY) - kJoint1Y;  // along link 1 from joint 1
constexpr double kLinkLength = 2.0 * kLinkHalfLength;
// Axial extent of each link's core box, from its joint.
const double kAxialLow[2] = {kLink0Centre - kLinkHalfLength, kLink1Centre - kLinkHalfLength};
const double kAxialHigh[2] = {kLink0Centre + kLinkHalfLength, kLink1Centre + kLinkHalfLength};

const double kBallMass = kBallDensity * kBox2dPi * kBallR * kBallR;
const double kBallInertia = 0.5 * kBallMass * kBallR * kBallR;
// Multiplying by these saves a division in each of the solver's hot spots.
const double kInvBallMass = 1.0 / kBallMass;
const double kInvBallInertia = 1.0 / kBallInertia;
const double kLinkMass[2] = {kLink0Density * 2 * kLinkHalfWidth * kLinkLength,
                             kLink1Density * 2 * kLinkHalfWidth * kLinkLength};
// Box2D's box inertia about its centre (the skin adds no mass).
const double kLinkInertia[2] = {
    kLinkMass[0] * (4.0 * kHalfWidth * kHalfWidth + kLinkLength * kLinkLength) / 12,
    kLinkMass[1] * (4.0 * kHalfWidth * kHalfWidth + kLinkLength * kLinkLength) / 12};
// Farthest core point of link 1 from joint 1, of link k from joint 0: bounds on how far a
// point moves per radian, for the time-of-impact search.
const double kLink1Reach = std::hypot(kAxialHigh[1], kHalfWidth);
const double kReachFromBase[2] = {std::hypot(kAxialHigh[0], kHalfWidth), kJointSpacing + kLink1Reach};
// Broad phase of ball against link: a ball centre farther than this from a
// link's centre is more than kFarSeparation from its skinned box (whose
// circumscribed circle has radius hypot(0.5, 0.05) + skin). That bound
// stands in for the separation: no contact, and the time-of-impact search
// advances from it safely (it only underestimates).
constexpr double kFarSeparation = 0.25;
const double kFarDistance = std::hypot(kLinkHalfLength, kHalfWidth) + kSkin + kBallR + kFarSeparation;

// Box2D mixes friction as sqrt(f1 f2) and restitution as max(r1, r2).
const double kBallLinkFriction = std::sqrt(double{kBallFriction} * kLinkFriction);
const double kBallWallFriction = std::sqrt(double{kBallFriction} * kWallFriction);
const double kLinkWallFriction = std::sqrt(double{kLinkFriction} * kWallFriction);
constexpr double kBallContactRestitution = kBallRestitution;  // max(ball 0.9, link or wall 0)

// The walls' inner faces as half-planes n.p >= offset (left, right, bottom, top).
struct Wall {
  double nx, ny, offset;
};
constexpr double kFaceLow = kWallHalfThickness, kFaceHigh = kTableSize - kWallHalfThickness;
constexpr Wall kWalls[4] = {{1, 0, kFaceLow}, {-1, 0, -kFaceHigh}, {0, 1, kFaceLow}, {0, -1, -kFaceHigh}};
// n.p for a point p: n is a signed unit axis, so one signed coordinate (the
// other product, 0 * y, would cost a multiply and an add and change nothing).
double along_normal(const Wall& w, double x, double y) { return w.nx != 0 ? w.nx * x : w.ny * y; }
// Link 1 can reach the left, right and bottom walls; link 0 reaches none but
// the bottom one, which its joint keeps it from colliding with.
constexpr int kLinkWalls = 3;

// Warm-start slots (see SoaTable::kSlots).
constexpr int kMotorSlot = 0, kLimitSlot = 2, kBallWallSlot = 6, kBallLinkSlot = 10, kCornerSlot = 12;

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
// Bitwise equality: a step that reproduces its state bit for bit, zeros' signs included, is a fixed point.
bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}
// Plain sqrt: no overflow to guard against here, and hypot is several times slower.
double length(double x, double y) { return std::sqrt(x * x + y * y); }

// Joint-space mass matrix of the two links, symmetric, and its inverse.
struct ArmMass {
  double m00, m01, m11;
  double i00, i01, i11;
};

ArmMass arm_mass(double cos_q1) {
  const double c = cos_q1;
  const double m1 = kLinkMass[1], a1 = kLink1Centre, l = kJointSpacing;
  ArmMass m;
  m.m11 = kLinkInertia[1] + m1 * a1 * a1;
  m.m01 = m.m11 + m1 * l * a1 * c;
  m.m00 = kLinkInertia[0] + kLinkMass[0] * kLink0Centre * kLink0Centre + m.m11 + m1 * l * l + 2 * m1 * l * a1 * c;
  const double det = m.m00 * m.m11 - m.m01 * m.m01;
  const double inv_det = 1.0 / det;
  m.i00 = m.m11 * inv_det;
  m.i01 = -m.m01 * inv_det;
  m.i11 = m.m00 * inv_det;
  return m;
}

// Where the links are: their unit axes (angle 0 points along +y), joint 1,
// and the sine and cosine of q1 (the mass matrix and Coriolis terms need them).
struct ArmPose {
  double ux[2], uy[2];
  double jx, jy;
  double sin_q1, cos_q1;
};

// Link 1's axis comes from the angle-sum identities: two sincos a pose.
ArmPose pose_from_trig(const double* trig) {
  const double s0 = trig[0], c0 = trig[1], s1 = trig[2], c1 = trig[3];
  ArmPose pose;
  pose.ux[0] = -s0;
  pose.uy[0] = c0;
  pose.ux[1] = -(s0 * c1 + c0 * s1);
  pose.uy[1] = c0 * c1 - s0 * s1;
  pose.jx = kBaseX + kJointSpacing * pose.ux[0];
  pose.jy = kBaseY + kJointSpacing * pose.uy[0];
  pose.sin_q1 = s1;
  pose.cos_q1 = c1;
  return pose;
}

ArmPose arm_pose(double q0, double q1) {
  double trig[4];
  sincos(q0, &trig[0], &trig[1]);
  sincos(q1, &trig[2], &trig[3]);
  return pose_from_trig(trig);
}

// The pose at (q0, q1), from a table's `cache` (q0, q1, sin q0, cos q0,
// sin q1, cos q1) when its angles have not moved since: the position
// correction computes the pose a step ends at, the next step starts there.
ArmPose cached_arm_pose(double q0, double q1, double* cache) {
  if (cache[0] != q0 || cache[1] != q1) {
    cache[0] = q0;
    cache[1] = q1;
    sincos(q0, &cache[2], &cache[3]);
    sincos(q1, &cache[4], &cache[5]);
  }
  return pose_from_trig(cache + 2);
}

double joint_x(const ArmPose& pose, int link) { return link == 0 ? kBaseX : pose.jx; }
double joint_y(const ArmPose& pose, int link) { return link == 0 ? kBaseY : pose.jy; }

// Generalised Jacobian of a link point's velocity along (dx, dy): the point's
// velocity is dq0 x (p - joint 0) + dq1 x (p - joint 1) on link 1.
void point_jacobian(const ArmPose& pose, int link, double px, double py, double dx, double dy, double* jq) {
  jq[0] = cross(px - kBaseX, py - kBaseY, dx, dy);
  jq[1] = link == 1 ? cross(px - pose.jx, py - pose.jy, dx, dy) : 0.0;
}

// A contact between the skinned surfaces: separation, unit normal (towards
// the ball, or into the table for a wall), and the point the solver acts at.
struct Contact {
  double s, nx, ny, px, py;
};

// The ball against link k's core box, as b2CollidePolygonAndCircle sees it.
Contact ball_link_contact(const ArmPose& pose, int link, double bx, double by) {
  const double ux = pose.ux[link], uy = pose.uy[link];
  const double dx = bx - joint_x(pose, link), dy = by - joint_y(pose, link);
  const double a = dx * ux + dy * uy, l = dx * uy - dy * ux;  // along u, along w = (uy, -ux)
  const double lo = kAxialLow[link], hi = kAxialHigh[link];
  double na, nl, distance;
  if (a >= lo && a <= hi && std::abs(l) <= kHalfWidth) {
    // Centre inside the core: out through the face of least penetration.
    distance = l - kHalfWidth, na = 0, nl = 1;
    if (-l - kHalfWidth > distance) distance = -l - kHalfWidth, na = 0, nl = -1;
    if (a - hi > distance) distance = a - hi, na = 1, nl = 0;
    if (lo - a > distance) distance = lo - a, na = -1, nl = 0;
  } else {
    const double ea = a - std::clamp(a, lo, hi), el = l - std::clamp(l, -kHalfWidth, kHalfWidth);
    distance = length(ea, el);
    const double inv_distance = 1.0 / distance;
    na = ea * inv_distance;
    nl = el * inv_distance;
  }
  Contact c;
  c.s = distance - (kBallR + kSkin);
  c.nx = na * ux + nl * uy;
  c.ny = na * uy - nl * ux;
  c.px = bx - c.nx * (kBallR + 0.5 * c.s);
  c.py = by - c.ny * (kBallR + 0.5 * c.s);
  return c;
}

// The ball's separation from link k, through the broad phase: a far ball
// gets kFarSeparation (and `c` is left unset), a near one its contact `c`.
double ball_link_separation(const ArmPose& pose, int link, double bx, double by, Contact& c) {
  const double centre = link == 0 ? kLink0Centre : kLink1Centre;
  const double dx = bx - (joint_x(pose, link) + centre * pose.ux[link]);
  const double dy = by - (joint_y(pose, link) + centre * pose.uy[link]);
  if (dx * dx + dy * dy > kFarDistance * kFarDistance) return kFarSeparation;
  c = ball_link_contact(pose, link, bx, by);
  return c.s;
}

Contact ball_wall_contact(int wall, double bx, double by) {
  const Wall& w = kWalls[wall];
  Contact c;
  c.s = along_normal(w, bx, by) - w.offset - (kBallR + kSkin);
  c.nx = w.nx;
  c.ny = w.ny;
  c.px = bx - w.nx * (kBallR + 0.5 * c.s);
  c.py = by - w.ny * (kBallR + 0.5 * c.s);
  return c;
}

// The four corners of link 1's core box.
struct Corners {
  double x[4], y[4];
};

Corners link1_corners(const ArmPose& pose) {
  Corners corners;
  for (int corner = 0; corner < 4; ++corner) {
    const double a = corner < 2 ? kAxialLow[1] : kAxialHigh[1];
    const double l = corner % 2 == 0 ? -kHalfWidth : kHalfWidth;
    corners.x[corner] = pose.jx + a * pose.ux[1] + l * pose.uy[1];
    corners.y[corner] = pose.jy + a * pose.uy[1] - l * pose.ux[1];
  }
  return corners;
}

// Corner k (0..3) of link 1's core box against a wall; both skins count.
Contact corner_wall_contact(const Corners& corners, int corner, int wall) {
  Contact c;
  c.px = corners.x[corner];
  c.py = corners.y[corner];
  const Wall& w = kWalls[wall];
  c.s = along_normal(w, c.px, c.py) - w.offset - 2 * kSkin;
  c.nx = w.nx;
  c.ny = w.ny;
  return c;
}

// The velocities a step solves for: joint speeds and the ball.
struct Velocity {
  double dq[2];
  double vx, vy, spin;
};

// One constraint row of the sequential-impulse solver: J v driven to
// `target`, the accumulated impulse kept in [lo, hi] (friction rows: within
// mu times the impulse of the normal row that follows them).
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

constexpr int kMaxRows = 2 + 4 + 2 * (4 + 2 + 3 * 4);
// The exact step takes active sets of up to this many free rows (the
// benchmark's largest is 8); larger ones are left to the sweeps.
constexpr int kMaxExactRows = 8;

// The free rows of an exact step: their Jacobians j, their velocity changes
// per unit impulse w (a following friction row's included), the velocity
// they lack (rhs) and their impulses.
struct FreeRows {
  double j[kMaxExactRows][5], w[kMaxExactRows][5];
  double rhs[kMaxExactRows], impulse[kMaxExactRows];

  // impulse += the solution of A delta = rhs, A[e][c] = j[e] . w[c], by
  // Gaussian elimination with partial pivoting; false if A is singular. The
  // size is a template argument so that the tiny loops unroll.
  template <int N>
  bool solve() {
    double a[N][N + 1];
    for (int c = 0; c < N; ++c)
      for (int e = 0; e < N; ++e)
        a[e][c] = j[e][0] * w[c][0] + j[e][1] * w[c][1] + j[e][2] * w[c][2] + j[e][3] * w[c][3] + j[e][4] * w[c][4];
    for (int e = 0; e < N; ++e) {
      a[e][N] = rhs[e];
      // Redundant rows (two corners flat on a wall) make A singular; a
      // tiny ridge picks one of the equivalent impulse splits.
      a[e][e] *= 1.0 + 1e-9;
    }
    // One division a pivot: the back substitution's chain then multiplies.
    double inverse_pivot[N];
    for (int c = 0; c < N; ++c) {
      int pivot = c;
      for (int e = c + 1; e < N; ++e)
        if (std::abs(a[e][c]) > std::abs(a[pivot][c])) pivot = e;
      if (!(std::abs(a[pivot][c]) > 1e-300)) return false;
      if (pivot != c)
        for (int k = c; k <= N; ++k) std::swap(a[c][k], a[pivot][k]);
      inverse_pivot[c] = 1.0 / a[c][c];
      for (int e = c + 1; e < N; ++e) {
        const double factor = a[e][c] * inverse_pivot[c];
        for (int k = c; k <= N; ++k) a[e][k] -= factor * a[c][k];
      }
    }
    double solved[N];
    for (int c = N - 1; c >= 0; --c) {
      double sum = a[c][N];
      for (int k = c + 1; k < N; ++k) sum -= a[c][k] * (solved[k] - impulse[k]);
      solved[c] = impulse[c] + sum * inverse_pivot[c];
    }
    for (int c = 0; c < N; ++c) impulse[c] = solved[c];
    return true;
  }
};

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

  // Newton's step on the active set the sweeps have found: the rows strictly
  // inside their bounds are solved together exactly, the others held at
  // their bounds (a friction row at its bound follows its normal's impulse).
  // Pinches and arms pressed against a wall couple their rows so strongly
  // that sweeps alone crawl there. Taken only if every impulse stays within
  // its bounds (returns whether it was); `converged` then confirms it, or
  // the sweeps go on from it.
  bool active_set_step(Velocity& v) {
    int free_rows[kMaxExactRows];
    double follow[kMaxRows];  // of a free normal row: +-mu if its friction row sits at a bound
    int n = 0;
    Velocity base = v;  // v with the following friction rows already at their new bound
    for (int r = 0; r < count; ++r) follow[r] = 0.0;
    for (int r = 0; r < count; ++r) {
      const Row& row = rows[r];
      if (row.impulse > row.lo && row.impulse < row.hi) {
        if (n == kMaxExactRows) return false;
        free_rows[n++] = r;
        continue;
      }
      const Row* normal = row.friction ? &rows[r + 1] : nullptr;
      if (normal == nullptr || !(normal->impulse > 0.0) || row.hi <= 0.0) continue;
      const double sign = row.impulse == row.hi ? 1.0 : -1.0;
      follow[r + 1] = sign * row.mu;
      apply(row, sign * row.mu * normal->impulse - row.impulse, base);
    }
    if (n == 0) return false;
    // A delta = b over the free rows; columns carry their following friction row.
    FreeRows free;
    for (int c = 0; c < n; ++c) {
      const int j = free_rows[c];
      const Row& col = rows[j];
      const double f = follow[j];
      const Row& t = rows[j > 0 ? j - 1 : j];
      free.j[c][0] = col.jq[0], free.j[c][1] = col.jq[1], free.j[c][2] = col.jb[0], free.j[c][3] = col.jb[1],
      free.j[c][4] = col.jb[2];
      free.w[c][0] = col.wq[0] + f * t.wq[0], free.w[c][1] = col.wq[1] + f * t.wq[1];
      free.w[c][2] = col.wb[0] + f * t.wb[0], free.w[c][3] = col.wb[1] + f * t.wb[1];
      free.w[c][4] = col.wb[2] + f * t.wb[2];
      free.rhs[c] = col.target - velocity(col, base);
      free.impulse[c] = col.impulse;
    }
    bool solved = false;
    switch (n) {
      case 1: solved = free.solve<1>(); break;
      case 2: solved = free.solve<2>(); break;
      case 3: solved = free.solve<3>(); break;
      case 4: solved = free.solve<4>(); break;
      case 5: solved = free.solve<5>(); break;
      case 6: solved = free.solve<6>(); break;
      case 7: solved = free.solve<7>(); break;
      case 8: solved = free.solve<8>(); break;
    }
    if (!solved) return false;
    double impulse[kMaxRows];
    for (int r = 0; r < count; ++r) impulse[r] = rows[r].impulse;
    for (int c = 0; c < n; ++c) impulse[free_rows[c]] = free.impulse[c];
    for (int r = 0; r < count; ++r)
      if (follow[r] != 0.0) impulse[r - 1] = follow[r] * impulse[r];
    // Within bounds (to the convergence tolerance), or not taken at all.
    for (int r = 0; r < count; ++r) {
      const Row& row = rows[r];
      const double lo = row.friction ? -row.mu * impulse[r + 1] : row.lo;
      const double hi = row.friction ? row.mu * impulse[r + 1] : row.hi;
      if (!(impulse[r] >= lo - kConverged && impulse[r] <= hi + kConverged)) return false;
    }
    for (int r = 0; r < count; ++r) {
      Row& row = rows[r];
      if (row.friction) row.hi = row.mu * std::max(impulse[r + 1], 0.0), row.lo = -row.hi;
      const double accumulated = std::clamp(impulse[r], row.lo, row.hi);
      apply(row, accumulated - row.impulse, v);
      row.impulse = accumulated;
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

  void solve(Velocity& v) {
    prepare(v, 0);
    iterate(v);
  }

  void iterate(Velocity& v) {
    for (int iteration = 0; iteration < kSolverIterations; ++iteration) {
      // Resting and pinned contacts start from last step's impulses and
      // converge at once: stop when no impulse moves any more.
      if (sweep(v) < kConverged) return;
      if ((kActiveSetSweeps >> iteration & 1u) && active_set_step(v) && converged(v)) return;
    }
  }
};

// A contact as a friction row then a normal row (Box2D's order). The normal
// row's target carries restitution or, for a speculative contact, the gap.
void add_contact(Solver& solver, const double* jq_n, const double* jb_n, const double* jq_t, const double* jb_t,
                 double mu, double target, int slot, const double* warm) {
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

double restitution_target(double approach) {
  return approach < -kRestitutionThreshold ? -kBallContactRestitution * approach : 0.0;
}

// The ball's contact row with a link or a wall along direction (dx, dy) at
// the contact point: ball velocity minus the link point's.
void ball_rows(const ArmPose& pose, int link, const Contact& c, double bx, double by, double dx, double dy,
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

// A free rigid body for the impact: a link cut from its joints, or a wall.
struct FreeBody {
  double inv_mass = 0, inv_inertia = 0;
  double cx = 0, cy = 0, vx = 0, vy = 0, w = 0;
};

// A contact of Box2D's time-of-impact sub-step: the struck pair, or the
// ball against a wall it touches, which the sub-step solves along.
struct ImpactContact {
  Contact c;
  double mu = 0;
  bool with_body = false;  // against the free body, else against a wall
};

// Box2D's time-of-impact sub-step for the ball against one free body (a
// link cut from its joints; none for a wall) and the walls the ball touches:
// friction and normal rows, restitution above the threshold, no joints.
// Returns the body's change of angular velocity.
double resolve_impact(const ImpactContact* contacts, int count, FreeBody body, double bx, double by, double& vx,
                      double& vy, double& spin) {
  struct Pair {
    double nx, ny, tx, ty, rbx, rby, rkx, rky, mass_n, mass_t, target, mu, pn = 0, pt = 0;
    bool with_body;
  } pairs[5];
  auto relative = [&](const Pair& p, double dx, double dy) {
    double v = dx * (vx - spin * p.rby) + dy * (vy + spin * p.rbx);
    if (p.with_body) v -= dx * (body.vx - body.w * p.rky) + dy * (body.vy + body.w * p.rkx);
    return v;
  };
  for (int k = 0; k < count; ++k) {
    const Contact& c = contacts[k].c;
    Pair& p = pairs[k];
    p.with_body = contacts[k].with_body;
    p.mu = contacts[k].mu;
    p.nx = c.nx, p.ny = c.ny, p.tx = -c.ny, p.ty = c.nx;
    p.rbx = c.px - bx, p.rby = c.py - by, p.rkx = c.px - body.cx, p.rky = c.py - body.cy;
    const double im = p.with_body ? body.inv_mass : 0.0, ii = p.with_body ? body.inv_inertia : 0.0;
    const double rn_b = cross(p.rbx, p.rby, p.nx, p.ny), rt_b = cross(p.rbx, p.rby, p.tx, p.ty);
    const double rn_k = cross(p.rkx, p.rky, p.nx, p.ny), rt_k = cross(p.rkx, p.rky, p.tx, p.ty);
    p.mass_n = 1.0 / (kInvBallMass + rn_b * rn_b * kInvBallInertia + im + ii * rn_k * rn_k);
    p.mass_t = 1.0 / (kInvBallMass + rt_b * rt_b * kInvBallInertia + im + ii * rt_k * rt_k);
    p.target = restitution_target(relative(p, p.nx, p.ny));
  }
  const double w0 = body.w;
  auto apply = [&](const Pair& p, double px, double py) {
    vx += px * kInvBallMass;
    vy += py * kInvBallMass;
    spin += cross(p.rbx, p.rby, px, py) * kInvBallInertia;
    if (!p.with_body) return;
    body.vx -= px * body.inv_mass;
    body.vy -= py * body.inv_mass;
    body.w -= cross(p.rkx, p.rky, px, py) * body.inv_inertia;
  };
  for (int iteration = 0; iteration < kImpactIterations; ++iteration)
    for (int k = 0; k < count; ++k) {
      Pair& p = pairs[k];
      const double t = std::clamp(p.pt - p.mass_t * relative(p, p.tx, p.ty), -p.mu * p.pn, p.mu * p.pn);
      apply(p, (t - p.pt) * p.tx, (t - p.pt) * p.ty);
      p.pt = t;
      const double n = std::max(0.0, p.pn - p.mass_n * (relative(p, p.nx, p.ny) - p.target));
      apply(p, (n - p.pn) * p.nx, (n - p.pn) * p.ny);
      p.pn = n;
    }
  return body.w - w0;
}

struct Limits {
  double lower, upper;
};
const Limits kLimits[2] = {{-kJoint0Limit, kJoint0Limit}, {-kJoint1Limit, kJoint1Limit}};

// The whole state of one table during a step.
struct Table {
  double q[2];
  Velocity v;
  double bx, by;
};

// Box2D's position iterations: push the contacts that were touching at the
// start of the step (bit `slot` of `manifolds`; Box2D corrects only those,
// a fresh overlap is its time of impact's business) back to one slop of
// penetration (Baumgarte), joints back inside their limits, until all are
// within tolerance.
void correct_positions(Table& t, unsigned manifolds, double* pose_cache) {
  for (int iteration = 0; iteration < kMaxPositionIterations; ++iteration) {
    const ArmPose pose = cached_arm_pose(t.q[0], t.q[1], pose_cache);
    const ArmMass m = arm_mass(pose.cos_q1);
    double deepest = 0.0;
    bool limits_ok = true;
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
    for (int k = 0; k < 2; ++k) {
      double C = 0;
      if (t.q[k] <= kLimits[k].lower) C = std::clamp(t.q[k] - kLimits[k].lower + kAngularSlop, -kMaxAngularCorrection, 0.0);
      if (t.q[k] >= kLimits[k].upper) C = std::clamp(t.q[k] - kLimits[k].upper - kAngularSlop, 0.0, kMaxAngularCorrection);
      limits_ok = limits_ok && std::abs(C) <= kAngularSlop;
      if (C == 0.0) continue;
      const double ikk = k == 0 ? m.i00 : m.i11;
      const double lambda = -C / ikk;
      t.q[0] += (k == 0 ? m.i00 : m.i01) * lambda;
      t.q[1] += (k == 0 ? m.i01 : m.i11) * lambda;
    }
    if (deepest >= -3 * kSlop && limits_ok) return;
  }
}

// The ball's sweep over what is left of a step, against the arm's.
struct Sweep {
  double q_from[2], q_to[2];
  double b_from[2], b_to[2];
  double ball_at(int axis, double f) const { return b_from[axis] + f * (b_to[axis] - b_from[axis]); }
  double q_at(int k, double f) const { return q_from[k] + f * (q_to[k] - q_from[k]); }
};

// Earliest fraction of the sweep at which the ball reaches the impact depth
// against link k, by conservative advancement from the separations `s_from`
// and `s_to` at the sweep's ends; > 1 if it does not. A sweep that ends clear
// of that depth has no impact, as b2TimeOfImpact concludes when its
// separation function is clear at the sweep's end: a ball riding on a link
// then costs one separation, not an advancement.
double link_impact_time(const Sweep& sweep, int link, double s_from, double s_to) {
  if (s_to >= kImpactSeparation + kImpactTolerance) return 2.0;
  const double moved = length(sweep.b_to[0] - sweep.b_from[0], sweep.b_to[1] - sweep.b_from[1]);
  const double d0 = std::abs(sweep.q_to[0] - sweep.q_from[0]), d1 = std::abs(sweep.q_to[1] - sweep.q_from[1]);
  const double rate = moved + d0 * kReachFromBase[link] + (link == 1 ? d1 * kLink1Reach : 0.0);
  double f = 0.0;
  for (int step = 0; step < kMaxAdvancementSteps; ++step) {
    const double s = step == 0 ? s_from
                               : ball_link_contact(arm_pose(sweep.q_at(0, f), sweep.q_at(1, f)), link,
                                                   sweep.ball_at(0, f), sweep.ball_at(1, f))
                                     .s;
    if (s < kImpactSeparation + kImpactTolerance) return step == 0 ? 2.0 : f;  // already that deep: no impact
    if (rate <= 0.0) return 2.0;
    f += (s - kImpactSeparation) / rate;
    if (f > 1.0) return 2.0;
  }
  return f;
}

// How far joint k is from its lower (side 0) or upper (side 1) limit.
double limit_gap(const double* q, int k, int side) {
  return side == 0 ? q[k] - kLimits[k].lower : kLimits[k].upper - q[k];
}

// Box2D 2.4's limits are speculative: the joint may close the gap to its
// limit within the step, no more. Only near ones can bind, and get a row.
bool limit_row_near(const double* q, int k, int side) { return limit_gap(q, k, side) <= 0.1; }
// The joint speed towards that limit that closes its gap within one step (0 past it).
double limit_closing_speed(const double* q, int k, int side) { return std::max(limit_gap(q, k, side), 0.0) / kStep; }
bool any_limit_row_near(const double* q) {
  return limit_row_near(q, 0, 0) || limit_row_near(q, 0, 1) || limit_row_near(q, 1, 0) || limit_row_near(q, 1, 1);
}

// The warm-start block of one table: this step's impulses replace last
// step's (a step touches a few of the 2 x kSlots entries, the others stay 0),
// noting whether any entry changed.
class WarmStart {
 public:
  WarmStart(double* kept, std::uint64_t& used) : kept_(kept), used_(used), last_used_(used) { used_ = 0; }
  void keep(int slot, bool tangent, double impulse) {
    const int entry = 2 * slot + (tangent ? 1 : 0);
    changed_ = changed_ || !same_bits(kept_[entry], impulse);
    kept_[entry] = impulse;
    used_ |= std::uint64_t{1} << entry;
  }
  // Clears the entries of last step that this one left out; true if the
  // block is not what it was.
  bool finish() {
    for (std::uint64_t bits = last_used_ & ~used_; bits != 0; bits &= bits - 1) kept_[__builtin_ctzll(bits)] = 0.0;
    return changed_ || used_ != last_used_;
  }

 private:
  double* kept_;
  std::uint64_t& used_;
  const std::uint64_t last_used_;
  bool changed_ = false;
};

// The motor rows, then the rows of the limits near enough to bind.
void add_joint_rows(Solver& solver, const double* q, const double* motor, const double* warm) {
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

// The contacts of a step, in the order their rows are built: ball-link,
// link 1 corner-wall, ball-wall.
struct Touches {
  static constexpr int kCorner = 2, kWall = -1;  // body: link 0 or 1 (ball-link), a corner, a wall (ball)
  struct Touch {
    Contact c;
    int slot;
    int body;
  };
  Touch list[2 + 3 * 4 + 4];
  int count = 0;
  unsigned slots = 0;  // bit `slot` for each
  void add(const Contact& c, int slot, int body) {
    list[count++] = {c, slot, body};
    slots |= 1u << slot;
  }
  // The touch in `slot`, which must be one of them.
  const Touch& at(int slot) const {
    int k = 0;
    while (list[k].slot != slot) ++k;
    return list[k];
  }
};

// The rows of a link 1 corner against a wall, before they join a solve.
struct CornerRows {
  double jq_n[2], jq_t[2];  // normal and tangent Jacobians (the arm's only)
  double target;            // of the normal row
  int slot;
};

CornerRows corner_rows(const ArmPose& pose, const Contact& c, int slot) {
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
void add_corner(Solver& solver, const CornerRows& corner, const double* warm) {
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

// The step's joints alone (no contact): each joint goes to its motor speed,
// or to its limit's speculative bound if the motor would cross it. That is
// the solver's fixed point when a free joint's torque stays within the
// motor's and a limited joint's motor pulls towards its limit (its limit
// impulse then >= 0), and no deferred corner would close its gap. Returns
// false, leaving t and the warm start untouched, when it is not.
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

// The arm alone against one link 1 corner, with no limit within reach, in
// closed form (arm_against_corner.hpp). Returns false, leaving t and the
// warm start untouched, when no row state fits or a deferred corner would
// close its gap: the sweeps then take the step.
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

// The ball alone against one wall: its normal row moves only the ball's
// speed along the normal (the contact point lies on it) and its friction row
// only the tangential speed and the spin, so each is solved exactly once,
// the normal first for the friction's bound.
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

constexpr unsigned kBallWallSlots = 0xFu << kBallWallSlot, kBallLinkSlots = 0x3u << kBallLinkSlot,
                   kCornerSlots = 0xFFFu << kCornerSlot;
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

SoaTable::SoaTable(std::size_t count)
    : q0_(count), q1_(count), dq0_(count), dq1_(count), ball_x_(count), ball_y_(count), ball_vx_(count),
      ball_vy_(count), ball_spin_(count), knock0_(count), knock1_(count) {
  warm_.assign(count * 2 * kSlots, 0.0);
  warm_used_.assign(count, 0);
  settled_.assign(count, 0);
  settled_motor_.assign(2 * count, 0.0);
  pose_cache_.assign(count * kPoseCacheSize, NAN);
  reset();
}

void SoaTable::reset() {
  SoaTableState start;
  start.ball_x = kBallStartX;
  start.ball_y = kBallStartY;
  for (std::size_t i = 0; i < size(); ++i) set_state(i, start);
}

SoaTableState SoaTable::state(std::size_t i) const {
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

void SoaTable::set_state(std::size_t i, const SoaTableState& s) {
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
  std::fill(&warm_[i * 2 * kSlots], &warm_[(i + 1) * 2 * kSlots], 0.0);
  warm_used_[i] = 0;
  settled_[i] = 0;
}

void SoaTable::observe(std::size_t i, double* observation) const {
  observation[0] = static_cast<float>(static_cast<float>(ball_x_[i]) + (-kTableCentre));
  observation[1] = static_cast<float>(static_cast<float>(ball_y_[i]) + (-kTableCentre));
  observation[2] = q0_[i];
  observation[3] = q1_[i];
  observation[4] = dq0_[i] + knock0_[i];
  observation[5] = dq1_[i] + knock1_[i];
}

void SoaTable::step(std::size_t i, const double* actions) {
  // A settled table, given the motor speeds it settled under, would step to
  // itself again (a controller's actions do not change when its observation
  // does not).
  const double motor[2] = {motor_speed(actions[0]), motor_speed(actions[1])};
  double* const settled_motor = &settled_motor_[2 * i];
  if (settled_[i] && same_bits(motor[0], settled_motor[0]) && same_bits(motor[1], settled_motor[1])) return;
  Table t{{q0_[i], q1_[i]}, {{dq0_[i], dq1_[i]}, ball_vx_[i], ball_vy_[i], ball_spin_[i]}, ball_x_[i], ball_y_[i]};
  const Table start = t;
  const double h = kStep;
  double* const pose_cache = &pose_cache_[i * kPoseCacheSize];
  const ArmPose pose = cached_arm_pose(t.q[0], t.q[1], pose_cache);
  const ArmMass m = arm_mass(pose.cos_q1);

  // Free motion: Coriolis and centrifugal torques on the arm, damping on the ball (Box2D's 1/(1 + h c)).
  {
    const double g = kLinkMass[1] * kJointSpacing * kLink1Centre * pose.sin_q1;
    const double c0 = -g * (2 * t.v.dq[0] * t.v.dq[1] + t.v.dq[1] * t.v.dq[1]), c1 = g * t.v.dq[0] * t.v.dq[0];
    t.v.dq[0] -= h * (m.i00 * c0 + m.i01 * c1);
    t.v.dq[1] -= h * (m.i01 * c0 + m.i11 * c1);
    t.v.vx *= 1.0 / (1.0 + h * kBallLinearDamping);
    t.v.vy *= 1.0 / (1.0 + h * kBallLinearDamping);
    t.v.spin *= 1.0 / (1.0 + h * kBallAngularDamping);
  }

  // This table's impulses of last step warm-start this step's rows; only the
  // entries a step wrote are nonzero, and warm_used_ says which.
  double* const kept = &warm_[i * 2 * kSlots];

  // Contacts touching at the start of the step (Box2D's manifolds), found
  // before any row is built: without them the joints alone decide the step.
  double ball_link_s[2];
  Touches touches;
  for (int link = 0; link < 2; ++link) {
    Contact c;
    ball_link_s[link] = ball_link_separation(pose, link, t.bx, t.by, c);
    if (ball_link_s[link] < 0) touches.add(c, kBallLinkSlot + link, link);
  }
  const Corners corners = link1_corners(pose);
  for (int wall = 0; wall < kLinkWalls; ++wall) {
    // One test a wall for the four corners: link 1 is near one wall at a time.
    const Wall& w = kWalls[wall];
    double nearest = HUGE_VAL;
    for (int corner = 0; corner < 4; ++corner)
      nearest = std::min(nearest, along_normal(w, corners.x[corner], corners.y[corner]));
    if (nearest - w.offset - 2 * kSkin >= kLinkSpeculativeMargin) continue;
    for (int corner = 0; corner < 4; ++corner) {
      const Contact c = corner_wall_contact(corners, corner, wall);
      if (c.s < kLinkSpeculativeMargin) touches.add(c, kCornerSlot + 4 * wall + corner, Touches::kCorner);
    }
  }
  for (int wall = 0; wall < 4; ++wall) {
    const Contact c = ball_wall_contact(wall, t.bx, t.by);
    if (c.s < 0) touches.add(c, kBallWallSlot + wall, Touches::kWall);
  }

  WarmStart store(kept, warm_used_[i]);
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
    // The ball on a link couples every row: one solve.
    solve_rows(t, m, pose, motor, touches, touches.slots, true, deferred, kept, store);
  } else {
    // The arm and the ball apart, two islands in Box2D's terms, each solved
    // alone, most steps in closed form.
    solve_arm_alone(t, m, pose, motor, touches, deferred, kept, store);
    solve_ball_alone(t, m, pose, touches, deferred, kept, store);
  }
  const bool warm_changed = store.finish();
  const unsigned manifolds = touches.slots;

  t.q[0] += h * t.v.dq[0];
  t.q[1] += h * t.v.dq[1];
  t.bx += h * t.v.vx;
  t.by += h * t.v.vy;

  const bool outside_limits = t.q[0] < kLimits[0].lower || t.q[0] > kLimits[0].upper ||
                              t.q[1] < kLimits[1].lower || t.q[1] > kLimits[1].upper;
  if (manifolds != 0 || outside_limits) correct_positions(t, manifolds, pose_cache);

  // Continuous collision of the ball (a bullet): the first time in the
  // step it would sink to the impact depth into a wall or a link, it is put
  // back there, the impact is solved against that body alone, and the ball
  // travels the rest of the step at its new velocity.
  const double knock_before[2] = {knock0_[i], knock1_[i]};
  knock0_[i] = knock1_[i] = 0.0;
  Sweep sweep{{start.q[0], start.q[1]}, {t.q[0], t.q[1]}, {start.bx, start.by}, {t.bx, t.by}};
  double elapsed = 0.0;  // fraction of the step before the sweep begins
  for (int impact = 0; impact < kMaxImpactsPerStep; ++impact) {
    double first = 2.0;
    int hit = -1;  // 0..3 a wall, 4 + k link k
    for (int wall = 0; wall < 4; ++wall) {
      const double from = ball_wall_contact(wall, sweep.b_from[0], sweep.b_from[1]).s;
      const double to = ball_wall_contact(wall, sweep.b_to[0], sweep.b_to[1]).s;
      if (from < kImpactSeparation + kImpactTolerance || to >= kImpactSeparation + kImpactTolerance) continue;
      const double f = (from - kImpactSeparation) / (from - to);
      if (f < first) first = f, hit = wall;
    }
    // The first sweep starts where the step did: its separations are known.
    double s_from[2] = {ball_link_s[0], ball_link_s[1]};
    if (impact > 0) {
      const ArmPose from = arm_pose(sweep.q_from[0], sweep.q_from[1]);
      for (int link = 0; link < 2; ++link)
        s_from[link] = ball_link_contact(from, link, sweep.b_from[0], sweep.b_from[1]).s;
    }
    // The sweep ends where the step does, at the pose the next step starts from.
    const ArmPose to = cached_arm_pose(sweep.q_to[0], sweep.q_to[1], pose_cache);
    for (int link = 0; link < 2; ++link) {
      Contact at_end;
      const double s_to = ball_link_separation(to, link, sweep.b_to[0], sweep.b_to[1], at_end);
      const double f = link_impact_time(sweep, link, s_from[link], s_to);
      if (f < first) first = f, hit = 4 + link;
    }
    if (hit < 0) break;

    const double bx = sweep.ball_at(0, first), by = sweep.ball_at(1, first);
    const double qa[2] = {sweep.q_at(0, first), sweep.q_at(1, first)};
    const ArmPose at = arm_pose(qa[0], qa[1]);
    ImpactContact contacts[5];
    int count = 1;
    FreeBody body;
    int link = -1;
    if (hit < 4) {
      contacts[0].c = ball_wall_contact(hit, bx, by);
      contacts[0].mu = kBallWallFriction;
    } else {
      link = hit - 4;
      contacts[0].c = ball_link_contact(at, link, bx, by);
      contacts[0].mu = kBallLinkFriction;
      contacts[0].with_body = true;
      const double centre = link == 0 ? kLink0Centre : kLink1Centre;
      body.cx = joint_x(at, link) + centre * at.ux[link];
      body.cy = joint_y(at, link) + centre * at.uy[link];
      body.inv_mass = 1.0 / kLinkMass[link];
      body.inv_inertia = 1.0 / kLinkInertia[link];
      // Velocity of the link's centre and its angular velocity, from the joint speeds.
      double jx[2], jy[2];
      point_jacobian(at, link, body.cx, body.cy, 1, 0, jx);
      point_jacobian(at, link, body.cx, body.cy, 0, 1, jy);
      body.vx = jx[0] * t.v.dq[0] + jx[1] * t.v.dq[1];
      body.vy = jy[0] * t.v.dq[0] + jy[1] * t.v.dq[1];
      body.w = t.v.dq[0] + (link == 1 ? t.v.dq[1] : 0.0);
    }
    for (int wall = 0; wall < 4; ++wall) {
      if (wall == hit) continue;
      const Contact touching = ball_wall_contact(wall, bx, by);
      if (touching.s >= 0) continue;
      contacts[count].c = touching;
      contacts[count++].mu = kBallWallFriction;
    }
    const Contact& c = contacts[0].c;
    const double knock = resolve_impact(contacts, count, body, bx, by, t.v.vx, t.v.vy, t.v.spin);

    const double rest = (1.0 - elapsed) * (1.0 - first);  // of the step, after the impact
    if (link >= 0) {
      // Box2D reads the knocked-back link's speed once, and its angle keeps
      // the rotation of the rest of the step; the motors take over next step.
      double shift = knock * rest * h;
      if (link == 0) {
        knock0_[i] += knock;
        knock1_[i] -= knock;
        t.q[0] = std::clamp(t.q[0] + shift, kLimits[0].lower, kLimits[0].upper);
        t.q[1] = std::clamp(t.q[1] - shift, kLimits[1].lower, kLimits[1].upper);
      } else {
        knock1_[i] += knock;
        t.q[1] = std::clamp(t.q[1] + shift, kLimits[1].lower, kLimits[1].upper);
      }
    }
    // Box2D's time-of-impact position step leaves the pair about a slop deep.
    const double out = -kSlop - c.s;
    sweep.b_from[0] = bx + (out > 0 ? out * c.nx : 0.0);
    sweep.b_from[1] = by + (out > 0 ? out * c.ny : 0.0);
    sweep.b_to[0] = sweep.b_from[0] + rest * h * t.v.vx;
    sweep.b_to[1] = sweep.b_from[1] + rest * h * t.v.vy;
    sweep.q_from[0] = qa[0];
    sweep.q_from[1] = qa[1];
    sweep.q_to[0] = t.q[0];
    sweep.q_to[1] = t.q[1];
    elapsed += (1.0 - elapsed) * first;
    t.bx = sweep.b_to[0];
    t.by = sweep.b_to[1];
  }

  settled_motor[0] = motor[0];
  settled_motor[1] = motor[1];
  settled_[i] = !warm_changed && same_bits(knock0_[i], knock_before[0]) && same_bits(knock1_[i], knock_before[1]) &&
                same_bits(t.q[0], start.q[0]) && same_bits(t.q[1], start.q[1]) && same_bits(t.v.dq[0], start.v.dq[0]) &&
                same_bits(t.v.dq[1], start.v.dq[1]) && same_bits(t.bx, start.bx) && same_bits(t.by, start.by) &&
                same_bits(t.v.vx, start.v.vx) && same_bits(t.v.vy, start.v.vy) && same_bits(t.v.spin, start.v.spin);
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
