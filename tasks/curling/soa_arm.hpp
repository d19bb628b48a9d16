#pragma once
// The arm in joint space: its mass matrix, where its links are at angles
// (q0, q1), how a link point moves with the joint speeds, and how far each
// joint is from its limits.
#include <algorithm>
#include <cmath>

#include "tasks/curling/soa_bodies.hpp"
#include "tasks/curling/soa_math.hpp"

namespace serene::curling::soa {

// Joint-space mass matrix of the two links, symmetric, and its inverse.
struct ArmMass {
  double m00, m01, m11;
  double i00, i01, i11;
};

inline ArmMass arm_mass(double cos_q1) {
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
inline ArmPose pose_from_trig(const double* trig) {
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

inline ArmPose arm_pose(double q0, double q1) {
  double trig[4];
  sincos(q0, &trig[0], &trig[1]);
  sincos(q1, &trig[2], &trig[3]);
  return pose_from_trig(trig);
}

// A table's last pose: q0, q1, sin q0, cos q0, sin q1, cos q1.
inline constexpr int kPoseCacheSize = 6;

// The pose at (q0, q1), from a table's `cache` when its angles have not
// moved since: the position correction computes the pose a step ends at,
// the next step starts there.
inline ArmPose cached_arm_pose(double q0, double q1, double* cache) {
  if (cache[0] != q0 || cache[1] != q1) {
    cache[0] = q0;
    cache[1] = q1;
    sincos(q0, &cache[2], &cache[3]);
    sincos(q1, &cache[4], &cache[5]);
  }
  return pose_from_trig(cache + 2);
}

inline double joint_x(const ArmPose& pose, int link) { return link == 0 ? kBaseX : pose.jx; }
inline double joint_y(const ArmPose& pose, int link) { return link == 0 ? kBaseY : pose.jy; }

// Generalised Jacobian of a link point's velocity along (dx, dy): the point's
// velocity is dq0 x (p - joint 0) + dq1 x (p - joint 1) on link 1.
inline void point_jacobian(const ArmPose& pose, int link, double px, double py, double dx, double dy, double* jq) {
  jq[0] = cross(px - kBaseX, py - kBaseY, dx, dy);
  jq[1] = link == 1 ? cross(px - pose.jx, py - pose.jy, dx, dy) : 0.0;
}

// The four corners of link 1's core box.
struct Corners {
  double x[4], y[4];
};

inline Corners link1_corners(const ArmPose& pose) {
  Corners corners;
  for (int corner = 0; corner < 4; ++corner) {
    const double a = corner < 2 ? kAxialLow[1] : kAxialHigh[1];
    const double l = corner % 2 == 0 ? -kHalfWidth : kHalfWidth;
    corners.x[corner] = pose.jx + a * pose.ux[1] + l * pose.uy[1];
    corners.y[corner] = pose.jy + a * pose.uy[1] - l * pose.ux[1];
  }
  return corners;
}

// How far joint k is from its lower (side 0) or upper (side 1) limit.
inline double limit_gap(const double* q, int k, int side) {
  return side == 0 ? q[k] - kLimits[k].lower : kLimits[k].upper - q[k];
}

// Box2D 2.4's limits are speculative: the joint may close the gap to its
// limit within the step, no more. Only near ones can bind, and get a row.
inline bool limit_row_near(const double* q, int k, int side) { return limit_gap(q, k, side) <= 0.1; }
// The joint speed towards that limit that closes its gap within one step (0 past it).
inline double limit_closing_speed(const double* q, int k, int side) {
  return std::max(limit_gap(q, k, side), 0.0) / kStep;
}
inline bool any_limit_row_near(const double* q) {
  return limit_row_near(q, 0, 0) || limit_row_near(q, 0, 1) || limit_row_near(q, 1, 0) || limit_row_near(q, 1, 1);
}

}  // namespace serene::curling::soa
