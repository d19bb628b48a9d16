#include "tasks/curling/soa_time_of_impact.hpp"

#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_collide.hpp"
#include "tasks/curling/soa_contact_solver.hpp"

namespace serene::curling::soa {

namespace {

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

// The sweep's earliest impact: its fraction of the sweep (> 1 if none) and
// what the ball strikes.
struct Impact {
  double at = 2.0;
  int hit = -1;  // 0..3 a wall, 4 + k link k
};

// `s_from`: the ball's separation from each link at the sweep's start.
Impact first_impact(const Sweep& sweep, const double* s_from, double* pose_cache) {
  Impact first;
  for (int wall = 0; wall < 4; ++wall) {
    const double from = ball_wall_contact(wall, sweep.b_from[0], sweep.b_from[1]).s;
    const double to = ball_wall_contact(wall, sweep.b_to[0], sweep.b_to[1]).s;
    if (from < kImpactSeparation + kImpactTolerance || to >= kImpactSeparation + kImpactTolerance) continue;
    const double f = (from - kImpactSeparation) / (from - to);
    if (f < first.at) first.at = f, first.hit = wall;
  }
  // The sweep ends where the step does, at the pose the next step starts from.
  const ArmPose to = cached_arm_pose(sweep.q_to[0], sweep.q_to[1], pose_cache);
  for (int link = 0; link < 2; ++link) {
    Contact at_end;
    const double s_to = ball_link_separation(to, link, sweep.b_to[0], sweep.b_to[1], at_end);
    const double f = link_impact_time(sweep, link, s_from[link], s_to);
    if (f < first.at) first.at = f, first.hit = 4 + link;
  }
  return first;
}

// The contacts of an impact on `hit` with the ball at (bx, by) and the arm
// at `at` moving at joint speeds `dq`: the struck pair first, then the other
// walls the ball touches; `body` becomes the struck link cut from its joints
// (a wall leaves it immovable). Returns how many.
int impact_contacts(int hit, double bx, double by, const ArmPose& at, const double* dq, ImpactContact* contacts,
                    FreeBody& body) {
  int count = 1;
  if (hit < 4) {
    contacts[0].c = ball_wall_contact(hit, bx, by);
    contacts[0].mu = kBallWallFriction;
  } else {
    const int link = hit - 4;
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
    body.vx = jx[0] * dq[0] + jx[1] * dq[1];
    body.vy = jy[0] * dq[0] + jy[1] * dq[1];
    body.w = dq[0] + (link == 1 ? dq[1] : 0.0);
  }
  for (int wall = 0; wall < 4; ++wall) {
    if (wall == hit) continue;
    const Contact touching = ball_wall_contact(wall, bx, by);
    if (touching.s >= 0) continue;
    contacts[count].c = touching;
    contacts[count++].mu = kBallWallFriction;
  }
  return count;
}

// Box2D reads the knocked-back link's speed once, and its angle keeps the
// rotation of the `rest` of the step; the motors take over next step.
void knock_back(int link, double knocked, double rest, double* q, double* knock) {
  double shift = knocked * rest * kStep;
  if (link == 0) {
    knock[0] += knocked;
    knock[1] -= knocked;
    q[0] = std::clamp(q[0] + shift, kLimits[0].lower, kLimits[0].upper);
    q[1] = std::clamp(q[1] - shift, kLimits[1].lower, kLimits[1].upper);
  } else {
    knock[1] += knocked;
    q[1] = std::clamp(q[1] + shift, kLimits[1].lower, kLimits[1].upper);
  }
}

}  // namespace

void solve_time_of_impact(Table& t, const Table& start, const double* start_separations, double* pose_cache,
                          double* knock) {
  const double h = kStep;
  knock[0] = knock[1] = 0.0;
  Sweep sweep{{start.q[0], start.q[1]}, {t.q[0], t.q[1]}, {start.bx, start.by}, {t.bx, t.by}};
  double elapsed = 0.0;  // fraction of the step before the sweep begins
  for (int impact = 0; impact < kMaxImpactsPerStep; ++impact) {
    // The first sweep starts where the step did: its separations are known.
    double s_from[2] = {start_separations[0], start_separations[1]};
    if (impact > 0) {
      const ArmPose from = arm_pose(sweep.q_from[0], sweep.q_from[1]);
      for (int link = 0; link < 2; ++link)
        s_from[link] = ball_link_contact(from, link, sweep.b_from[0], sweep.b_from[1]).s;
    }
    const Impact first = first_impact(sweep, s_from, pose_cache);
    if (first.hit < 0) break;

    const double bx = sweep.ball_at(0, first.at), by = sweep.ball_at(1, first.at);
    const double qa[2] = {sweep.q_at(0, first.at), sweep.q_at(1, first.at)};
    ImpactContact contacts[5];
    FreeBody body;
    const int count = impact_contacts(first.hit, bx, by, arm_pose(qa[0], qa[1]), t.v.dq, contacts, body);
    const Contact& c = contacts[0].c;
    const double knocked = resolve_impact(contacts, count, body, bx, by, t.v.vx, t.v.vy, t.v.spin);
    const double rest = (1.0 - elapsed) * (1.0 - first.at);  // of the step, after the impact
    if (first.hit >= 4) knock_back(first.hit - 4, knocked, rest, t.q, knock);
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
    elapsed += (1.0 - elapsed) * first.at;
    t.bx = sweep.b_to[0];
    t.by = sweep.b_to[1];
  }
}

}  // namespace serene::curling::soa
