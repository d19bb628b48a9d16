#pragma once
// Structure-of-arrays state of a tile of robots stepped in lockstep.
#include <cstddef>
#include <vector>

#include "tasks/hardmaze/hardmaze_task.hpp"
#include "tasks/hardmaze/robot_motion.hpp"

namespace serene::hardmaze {

// A task's start pose and lasers in the float values the simulator uses.
struct MazeScene {
  explicit MazeScene(const HardmazeTask& task);

  Pose start;
  float laser_range;
  std::vector<float> laser_angles;
};

class MazeBatch {
 public:
  // `math`: the motion's and lasers' sines and cosines.
  MazeBatch(const MazeMap& map, const MazeScene& scene, std::size_t count, MathMode math = MathMode::exact);

  std::size_t size() const { return x_.size(); }
  // Every robot at the start pose, then the reference protocol's zero move,
  // which reads the sensors there.
  void reset();
  // Observation of robot i: the lasers in the scene's order (+45, 0, -45 by
  // default) clipped to [0, range] (range for no hit), then the left and
  // right bumpers as 0/1.
  void observe(std::size_t i, double* observation) const;
  // One step of robot i with wheel displacements (clipped to +-4).
  void step(std::size_t i, const double* actions);
  // Robots are never known to be at rest: every one runs the whole episode.
  bool settled(std::size_t) const { return false; }

  Pose pose(std::size_t i) const { return {x_[i], y_[i], theta_[i]}; }
  float laser(std::size_t i, int k) const { return laser_[i * lasers_ + k]; }
  bool left_bumper(std::size_t i) const { return left_bumper_[i] != 0; }
  bool right_bumper(std::size_t i) const { return right_bumper_[i] != 0; }
  // Whether the robot ever hit a wall this episode (libfastsim's sticky flag).
  bool collided(std::size_t i) const { return collided_[i] != 0; }

 private:
  void move(std::size_t i, float d_left, float d_right);
  template <class Math>
  void move_with(std::size_t i, float d_left, float d_right);

  const MazeMap& map_;
  const MathMode math_;
  const MazeScene scene_;
  const std::size_t lasers_;
  std::vector<float> x_, y_, theta_;
  std::vector<float> laser_;  // raw distances, -1 for no hit: laser k of robot i at i * lasers_ + k
  std::vector<unsigned char> left_bumper_, right_bumper_, collided_;
};

}  // namespace serene::hardmaze
