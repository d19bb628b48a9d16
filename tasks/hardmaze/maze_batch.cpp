#include "tasks/hardmaze/maze_batch.hpp"

#include <algorithm>

namespace serene::hardmaze {

MazeScene::MazeScene(const HardmazeTask& task)
    : start{static_cast<float>(task.start_x), static_cast<float>(task.start_y),
            degrees_to_radians(task.start_theta_degrees)},
      laser_range(static_cast<float>(task.laser_range)) {
  for (double angle : task.laser_angles_degrees) laser_angles.push_back(degrees_to_radians(angle));
}

MazeBatch::MazeBatch(const MazeMap& map, const MazeScene& scene, std::size_t count, MathMode math)
    : map_(map),
      math_(math),
      scene_(scene),
      lasers_(scene.laser_angles.size()),
      x_(count),
      y_(count),
      theta_(count),
      laser_(lasers_ * count),
      left_bumper_(count),
      right_bumper_(count),
      collided_(count) {
  reset();
}

void MazeBatch::reset() {
  std::fill(collided_.begin(), collided_.end(), 0);
  for (std::size_t i = 0; i < size(); ++i) {
    x_[i] = scene_.start.x;
    y_[i] = scene_.start.y;
    theta_[i] = scene_.start.theta;
    move(i, 0.0f, 0.0f);
  }
}

void MazeBatch::observe(std::size_t i, double* observation) const {
  const float* lasers = &laser_[i * lasers_];
  const float range = scene_.laser_range;
  for (std::size_t k = 0; k < lasers_; ++k)
    observation[k] = lasers[k] < 0 ? range : std::clamp(lasers[k], 0.0f, range);
  observation[lasers_] = left_bumper_[i];
  observation[lasers_ + 1] = right_bumper_[i];
}

void MazeBatch::step(std::size_t i, const double* actions) {
  move(i, static_cast<float>(std::clamp<double>(actions[0], -kMaxWheelStep, kMaxWheelStep)),
       static_cast<float>(std::clamp<double>(actions[1], -kMaxWheelStep, kMaxWheelStep)));
}

void MazeBatch::move(std::size_t i, float d_left, float d_right) {
  math_ == MathMode::fast ? move_with<FastMath>(i, d_left, d_right) : move_with<ExactMath>(i, d_left, d_right);
}

template <class Math>
void MazeBatch::move_with(std::size_t i, float d_left, float d_right) {
  Pose pose{x_[i], y_[i], theta_[i]};
  const Contact contact = move_robot<Math>(map_, pose, d_left, d_right);
  x_[i] = pose.x;
  y_[i] = pose.y;
  theta_[i] = pose.theta;
  left_bumper_[i] = contact.left_bumper;
  right_bumper_[i] = contact.right_bumper;
  collided_[i] |= contact.collided;
  // Locals: the calls below could otherwise change them, as far as the compiler knows.
  const float* angles = scene_.laser_angles.data();
  const float range = scene_.laser_range;
  float* lasers = &laser_[i * lasers_];
  for (std::size_t k = 0, n = lasers_; k < n; ++k) lasers[k] = laser_distance<Math>(map_, pose.x, pose.y, pose.theta, angles[k], range);
}

}  // namespace serene::hardmaze
