#pragma once
// libfastsim's differential-drive kinematics, collision disc, bumpers and
// lasers for one robot, with its float/double semantics (tests/data/README.md,
// "libfastsim details that decide bit-exactness").
#include "engine/math_mode.hpp"
#include "tasks/hardmaze/hardmaze_spec.hpp"
#include "tasks/hardmaze/maze_map.hpp"

namespace serene::hardmaze {

struct Pose {
  float x, y, theta;
};

// Into (-pi, pi]: compares with and subtracts the double 2 pi, back to float.
float normalize_angle(float a);
double normalize_angle(double a);

// Exact-arc move by wheel displacements d_left, d_right (Posture::move).
// Math, here and below: the sines and cosines' (engine/math_mode.hpp).
template <class Math = ExactMath>
Pose arc_move(const Pose& from, float d_left, float d_right);

struct Contact {
  bool collided = false;
  bool left_bumper = false;
  bool right_bumper = false;
};

// Walls in the pixel disc of radius round(10/3) = 3 around the robot's pixel,
// and the bumpers they press for heading `theta`.
Contact check_collision(const MazeMap& map, float x, float y, float theta);

// Distance from (x, y) to the first wall pixel along a laser at `angle` from
// the heading, or -1 if the ray of `range` meets none.
template <class Math = ExactMath>
float laser_distance(const MazeMap& map, float x, float y, float theta, float angle, float range = kLaserRange);

// Supercover Bresenham walk in pixel space from (x1, y1) to (x2, y2) with
// libfastsim's extra side pixels: true and the pixel reached at the first
// step that meets a wall (the start pixel counts from the first step on).
// Skips the free stretches the map's clearance vouches for.
bool first_wall_on_line(const MazeMap& map, int x1, int y1, int x2, int y2, int& hit_x, int& hit_y);
// The same walk step by step, as libfastsim does it: the tests' reference.
bool first_wall_on_line_stepwise(const MazeMap& map, int x1, int y1, int x2, int y2, int& hit_x, int& hit_y);

// Robot::move: tentative arc move; on a collision the position reverts and the
// new heading stays. Returns the contact found at the tentative pose.
template <class Math = ExactMath>
Contact move_robot(const MazeMap& map, Pose& pose, float d_left, float d_right);

}  // namespace serene::hardmaze
