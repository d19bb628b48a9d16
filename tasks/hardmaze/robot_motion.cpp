#include "tasks/hardmaze/robot_motion.hpp"

#include <array>
#include <cmath>
#include <algorithm>
#include <cstdlib>

#include "tasks/hardmaze/exact_divisor.hpp"

namespace serene::hardmaze {

float normalize_angle(float a) {
  while (a > M_PI) a = static_cast<float>(a - 2 * M_PI);
  while (a < -M_PI) a = static_cast<float>(a + 2 * M_PI);
  return a;
}

double normalize_angle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

template <class Math>
Pose arc_move(const Pose& from, float d_left, float d_right) {
  const float alpha = (d_right - d_left) / kWheelBase;
  if (std::fabs(alpha) > 1e-10) {
    const float r = d_left / alpha + kWheelBase / 2;
    // Displacement in the robot frame, rounded to float before the rotation.
    double sin_alpha, cos_alpha;
    Math::sincos(static_cast<double>(alpha), sin_alpha, cos_alpha);
    const float dx = static_cast<float>((cos_alpha - 1) * r);
    const float dy = static_cast<float>(sin_alpha * r);
    const double phi = static_cast<float>(from.theta - M_PI / 2);
    double sin_phi, cos_phi;
    Math::sincos(phi, sin_phi, cos_phi);
    const float rotated_x = static_cast<float>(cos_phi * dx - sin_phi * dy);
    const float rotated_y = static_cast<float>(cos_phi * dy + sin_phi * dx);
    return {rotated_x + from.x, rotated_y + from.y, normalize_angle(normalize_angle(alpha) + from.theta)};
  }
  double sin_theta, cos_theta;
  Math::sincos(static_cast<double>(from.theta), sin_theta, cos_theta);
  const float dx = static_cast<float>(d_left * cos_theta);
  const float dy = static_cast<float>(d_left * sin_theta);
  return {dx + from.x, dy + from.y, normalize_angle(0.0f + from.theta)};
}

namespace {

// Pixels of the collision disc, with the bearing atan2(dj, di) of each.
// libfastsim scans a box of [round((x-14)/3), round((x+14)/3)) pixels for
// them, which always holds the whole disc (tested).
struct DiscPixel {
  int di, dj;
  double bearing;
};

constexpr int kDiscRadius = 3;  // real_to_pixel(10)

std::array<DiscPixel, 29> make_disc() {
  std::array<DiscPixel, 29> disc{};
  int n = 0;
  for (int di = -kDiscRadius; di <= kDiscRadius; ++di)
    for (int dj = -kDiscRadius; dj <= kDiscRadius; ++dj)
      if (di * di + dj * dj <= kDiscRadius * kDiscRadius)
        disc[n++] = {di, dj, std::atan2(static_cast<double>(dj), static_cast<double>(di))};
  return disc;
}

const std::array<DiscPixel, 29> kDisc = make_disc();

}  // namespace

Contact check_collision(const MazeMap& map, float x, float y, float theta) {
  const int px = map.to_pixel(x), py = map.to_pixel(y);
  Contact contact;
  // The disc lies within Chebyshev distance 3: clearance 4 or more means no wall.
  if (map.clearance_at(map.cell(px, py)) > kDiscRadius) return contact;
  for (const DiscPixel& pixel : kDisc) {
    if (!map.wall(px + pixel.di, py + pixel.dj)) continue;
    contact.collided = true;
    const float bearing = static_cast<float>(normalize_angle(pixel.bearing - theta));
    if (bearing > 0 && bearing < M_PI / 2.0) contact.right_bumper = true;
    if (bearing < 0 && bearing > -M_PI / 2.0) contact.left_bumper = true;
  }
  return contact;
}

namespace {

// The walk of libfastsim's Map::check_inter_pixel, in terms of its major
// axis (the longer one; y on ties) and minor axis. After i major steps it has
// made m_i = floor((major + 2 i minor - 1) / (2 major)) minor steps and its
// error term is e_i = major + 2 i minor - 2 major m_i, in (0, 2 major]: that
// closed form lets the walk jump ahead. Its division is exact by
// ExactDivisor: the numerator is at most 2 major^2 + major - 1 and major, the
// laser's reach in pixels, at most MazeMap::kMargin = 48; exact up to 1000.
class LineWalk {
 public:
  LineWalk(const MazeMap& map, int x1, int y1, int x2, int y2)
      : map_(map),
        x1_(x1),
        y1_(y1),
        sign_x_(x2 < x1 ? -1 : 1),
        sign_y_(y2 < y1 ? -1 : 1),
        y_major_(std::abs(y2 - y1) >= std::abs(x2 - x1)),
        major_(y_major_ ? std::abs(y2 - y1) : std::abs(x2 - x1)),
        minor_(y_major_ ? std::abs(x2 - x1) : std::abs(y2 - y1)),
        two_major_(std::max(2 * major_, 1)) {
    const std::ptrdiff_t step_x = sign_x_, step_y = sign_y_ * map.stride();
    major_offset_ = y_major_ ? step_y : step_x;
    minor_offset_ = y_major_ ? step_x : step_y;
    start_ = cell_ = map.cell(x1, y1);
    error_ = major_;
  }

  int steps() const { return major_; }
  int done() const { return done_; }
  std::size_t cell() const { return cell_; }

  // Takes the next step; true if it meets a wall: its main pixel, and when
  // it also steps on the minor axis, the side pixel(s) the line crosses.
  bool step_meets_wall() {
    const int previous = error_;
    ++done_;
    cell_ += major_offset_;
    error_ += 2 * minor_;
    bool wall = false;
    if (error_ > 2 * major_) {
      error_ -= 2 * major_;
      ++minor_done_;
      cell_ += minor_offset_;
      const int sum = error_ + previous;
      if (sum <= 2 * major_) wall |= map_.wall_at(cell_ - minor_offset_);
      if (sum >= 2 * major_) wall |= map_.wall_at(cell_ - major_offset_);
    }
    return wall | map_.wall_at(cell_);
  }
  // Moves to the state after `steps` major steps without testing anything.
  void jump_to(int steps) {
    done_ = steps;
    minor_done_ = static_cast<int>(two_major_.divide(static_cast<std::uint32_t>(major_ + 2 * steps * minor_ - 1)));
    error_ = major_ + 2 * steps * minor_ - 2 * major_ * minor_done_;
    cell_ = start_ + steps * major_offset_ + minor_done_ * minor_offset_;
  }
  void pixel(int& x, int& y) const {
    x = x1_ + sign_x_ * (y_major_ ? minor_done_ : done_);
    y = y1_ + sign_y_ * (y_major_ ? done_ : minor_done_);
  }

 private:
  const MazeMap& map_;
  int x1_, y1_, sign_x_, sign_y_;
  bool y_major_;
  int major_, minor_;
  ExactDivisor two_major_;  // 2 major (1 for a line of no steps, which never jumps)
  std::ptrdiff_t major_offset_, minor_offset_;
  std::size_t start_, cell_;
  int done_ = 0, minor_done_ = 0, error_;
};

}  // namespace

bool first_wall_on_line_stepwise(const MazeMap& map, int x1, int y1, int x2, int y2, int& hit_x, int& hit_y) {
  LineWalk walk(map, x1, y1, x2, y2);
  // A wall under the start pixel is reported at the first step.
  bool hit = map.wall(x1, y1);
  while (walk.done() < walk.steps()) {
    hit = walk.step_meets_wall() || hit;
    if (hit) {
      walk.pixel(hit_x, hit_y);
      return true;
    }
  }
  return false;
}

bool first_wall_on_line(const MazeMap& map, int x1, int y1, int x2, int y2, int& hit_x, int& hit_y) {
  LineWalk walk(map, x1, y1, x2, y2);
  if (walk.steps() == 0) return false;
  if (map.wall(x1, y1)) {
    walk.jump_to(1);
    walk.pixel(hit_x, hit_y);
    return true;
  }
  // Every pixel that the next k steps test lies within Chebyshev distance k
  // of the current main pixel, so a clearance c there lets the walk skip
  // c - 1 steps: they cannot meet a wall.
  while (walk.done() < walk.steps()) {
    const int clearance = map.clearance_at(walk.cell());
    if (clearance >= 2) {
      walk.jump_to(std::min(walk.steps(), walk.done() + clearance - 1));
    } else if (walk.step_meets_wall()) {
      walk.pixel(hit_x, hit_y);
      return true;
    }
  }
  return false;
}

template <class Math>
float laser_distance(const MazeMap& map, float x, float y, float theta, float angle, float range) {
  const float direction = angle + theta;
  float sine, cosine;
  Math::sincos(direction, sine, cosine);
  const float end_x = cosine * range + x;
  const float end_y = sine * range + y;
  int hit_x = 0, hit_y = 0;
  if (!first_wall_on_line(map, map.to_pixel(x), map.to_pixel(y), map.to_pixel(end_x), map.to_pixel(end_y),
                          hit_x, hit_y))
    return -1.0f;
  const float dx = x - map.to_world(hit_x);
  const float dy = y - map.to_world(hit_y);
  return std::sqrt(dx * dx + dy * dy);
}

template <class Math>
Contact move_robot(const MazeMap& map, Pose& pose, float d_left, float d_right) {
  const Pose tentative = arc_move<Math>(pose, d_left, d_right);
  const Contact contact = check_collision(map, tentative.x, tentative.y, tentative.theta);
  if (contact.collided)
    pose.theta = tentative.theta;
  else
    pose = tentative;
  return contact;
}

template Pose arc_move<ExactMath>(const Pose& from, float d_left, float d_right);
template Pose arc_move<FastMath>(const Pose& from, float d_left, float d_right);
template float laser_distance<ExactMath>(const MazeMap& map, float x, float y, float theta, float angle, float range);
template float laser_distance<FastMath>(const MazeMap& map, float x, float y, float theta, float angle, float range);
template Contact move_robot<ExactMath>(const MazeMap& map, Pose& pose, float d_left, float d_right);
template Contact move_robot<FastMath>(const MazeMap& map, Pose& pose, float d_left, float d_right);

}  // namespace serene::hardmaze
