#pragma once
// The SoA physics' narrow phase: the ball against a link or a wall, a link 1
// corner against a wall, each as one contact between the skinned surfaces.
#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_bodies.hpp"
#include "tasks/curling/soa_math.hpp"
#include "tasks/curling/soa_tuning.hpp"

namespace serene::curling::soa {

// Separation, unit normal (towards the ball, or into the table for a wall),
// and the point the solver acts at.
struct Contact {
  double s, nx, ny, px, py;
};

// The ball against link k's core box, as b2CollidePolygonAndCircle sees it.
inline Contact ball_link_contact(const ArmPose& pose, int link, double bx, double by) {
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
inline double ball_link_separation(const ArmPose& pose, int link, double bx, double by, Contact& c) {
  const double centre = link == 0 ? kLink0Centre : kLink1Centre;
  const double dx = bx - (joint_x(pose, link) + centre * pose.ux[link]);
  const double dy = by - (joint_y(pose, link) + centre * pose.uy[link]);
  if (dx * dx + dy * dy > kFarDistance * kFarDistance) return kFarSeparation;
  c = ball_link_contact(pose, link, bx, by);
  return c.s;
}

inline Contact ball_wall_contact(int wall, double bx, double by) {
  const Wall& w = kWalls[wall];
  Contact c;
  c.s = along_normal(w, bx, by) - w.offset - (kBallR + kSkin);
  c.nx = w.nx;
  c.ny = w.ny;
  c.px = bx - w.nx * (kBallR + 0.5 * c.s);
  c.py = by - w.ny * (kBallR + 0.5 * c.s);
  return c;
}

// Corner k (0..3) of link 1's core box against a wall; both skins count.
inline Contact corner_wall_contact(const Corners& corners, int corner, int wall) {
  Contact c;
  c.px = corners.x[corner];
  c.py = corners.y[corner];
  const Wall& w = kWalls[wall];
  c.s = along_normal(w, c.px, c.py) - w.offset - 2 * kSkin;
  c.nx = w.nx;
  c.ny = w.ny;
  return c;
}

}  // namespace serene::curling::soa
