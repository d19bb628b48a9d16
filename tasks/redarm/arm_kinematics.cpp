#include "tasks/redarm/arm_kinematics.hpp"

#include <cmath>
#include <cstdint>

namespace serene::redarm {

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::none: return "";
    case StopReason::speed: return "speed";
    case StopReason::arena: return "arena";
    case StopReason::wall: return "wall";
    case StopReason::self: return "self";
  }
  return "";
}

template <class Math>
void forward_kinematics(const double* angles, Posture& out) {
  // Each loop apart: the divisions vectorise, and FastMath's sines and cosines.
  for (int i = 0; i < kJoints; ++i) out.observation[i] = joint_observation(angles[i]);
  double t[kJoints], sine[kJoints], cosine[kJoints];
  double sum = M_PI / 2;
  for (int i = 0; i < kJoints; ++i) t[i] = sum += out.observation[i] * M_PI;
  for (int i = 0; i < kJoints; ++i) Math::sincos(t[i], sine[i], cosine[i]);
  double px = kBaseX, py = kBaseY;
  out.x[0] = px;
  out.y[0] = py;
  for (int i = 0; i < kJoints; ++i) {
    px += kSegmentLength * cosine[i];
    py += kSegmentLength * sine[i];
    out.x[i + 1] = px;
    out.y[i + 1] = py;
  }
}

template void forward_kinematics<ExactMath>(const double* angles, Posture& out);
template void forward_kinematics<FastMath>(const double* angles, Posture& out);

std::array<double, kJoints> start_angles() {
  const double first = 1.0 * 4 * M_PI / 20;
  const double last = first / 4;
  const double step = (last - first) / (kJoints - 1);
  std::array<double, kJoints> angles{};
  for (int i = 0; i < kJoints - 1; ++i) angles[i] = i * step + first;
  angles[kJoints - 1] = last;
  return angles;
}

namespace {

// The points repeated cyclically (point i at i, i + kPoints, ...) so that the
// tests run fixed-length loops over whole vectors of 4 doubles, which the
// compiler vectorises; a point seen twice changes no outcome.
struct CyclicPoints {
  static constexpr int kLanes = (kPoints + 3) / 4 * 4;
  // Every pair of points is (a, a + k mod kPoints) for one a and one k in 1..kMaxOffset (kPoints is odd).
  static constexpr int kMaxOffset = kPoints / 2;
  double x[kLanes + kMaxOffset], y[kLanes + kMaxOffset];

  explicit CyclicPoints(const Posture& p) {
    for (int i = 0; i < kLanes + kMaxOffset; ++i) {
      x[i] = p.x[i % kPoints];
      y[i] = p.y[i % kPoints];
    }
  }
};

// The tests below combine comparisons with | and & rather than || and &&, and
// run over every point: branch-free loops, cheaper than mispredicted early
// exits. Their flags are as wide as the doubles compared (Flag), or the loops
// do not vectorise.
using Flag = std::int64_t;

bool outside_arena(const CyclicPoints& p) {
  Flag outside = 0;
  for (int i = 0; i < CyclicPoints::kLanes; ++i)
    outside |= (p.x[i] < 0) | (p.x[i] >= 1) | (p.y[i] < 0) | (p.y[i] >= 1);
  return outside != 0;
}

Flag inside_wall(const Wall& wall, double x, double y) {
  return (wall.x < x) & (x < wall.x + wall.w) & (wall.y < y) & (y < wall.y + wall.h);
}

bool inside_a_wall(const CyclicPoints& p) {
  Flag inside = 0;
  for (int i = 0; i < CyclicPoints::kLanes; ++i) {
    const double x = p.x[i], y = p.y[i];
    inside |= inside_wall(kWalls[0], x, y) | inside_wall(kWalls[1], x, y) | inside_wall(kWalls[2], x, y) |
              inside_wall(kWalls[3], x, y);
  }
  return inside != 0;
}

// All 210 pairs, as (a, a + k): |x_b - x_a| is the same bits either way
// round, so the outcome is that of any order of the pairs.
bool self_collides(const CyclicPoints& p) {
  Flag collides = 0;
  for (int k = 1; k <= CyclicPoints::kMaxOffset; ++k)
    for (int a = 0; a < CyclicPoints::kLanes; ++a)
      collides |= std::fabs(p.x[a + k] - p.x[a]) + std::fabs(p.y[a + k] - p.y[a]) < kSelfCollisionDistance;
  return collides != 0;
}

}  // namespace

StopReason check_posture(const Posture& next, double old_end_x, double old_end_y, double last_joint_speed) {
  const double dx = next.end_x() - old_end_x;
  const double dy = next.end_y() - old_end_y;
  if (std::sqrt(dx * dx + dy * dy) / 2 + last_joint_speed > kMaxEndEffectorSpeed)
    return StopReason::speed;
  const CyclicPoints points(next);
  if (outside_arena(points)) return StopReason::arena;
  if (inside_a_wall(points)) return StopReason::wall;
  if (self_collides(points)) return StopReason::self;
  return StopReason::none;
}

}  // namespace serene::redarm
