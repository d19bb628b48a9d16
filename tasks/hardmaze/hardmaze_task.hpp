#pragma once
// A HardMaze-family task as data: the maze, the world's size, the start pose,
// the lasers and the reward areas. Its defaults are the reference scene
// (hardmaze_spec.hpp); a task file (docs/task_files.md) changes them
// without recompiling. A plain struct, so other front ends can build one.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/network.hpp"
#include "engine/reward_areas.hpp"
#include "tasks/hardmaze/hardmaze_spec.hpp"

namespace serene::hardmaze {

constexpr int kMaxLasers = 16;
// A laser reaches at most 40 pixels, within MazeMap::kMargin of the map.
constexpr double kMaxLaserRange = 40 * kWorldUnitsPerPixel;
constexpr double kMaxWorldSize = 6000.0;

struct HardmazeTask {
  std::string map;  // the maze bitmap; empty: the one --map names
  double world_size = kWorldSize;
  double start_x = kStartX, start_y = kStartY, start_theta_degrees = kStartThetaDegrees;
  double laser_range = kLaserRange;
  std::vector<double> laser_angles_degrees{std::begin(kLaserAngleDegrees), std::end(kLaserAngleDegrees)};
  std::vector<RewardArea> reward_areas = kRewardAreas;  // in world units, y down

  int lasers() const { return static_cast<int>(laser_angles_degrees.size()); }
  // The map's side in pixels: world_size / kWorldUnitsPerPixel.
  int map_pixels() const { return static_cast<int>(world_size / kWorldUnitsPerPixel); }
  // The controller: one input per laser, then the two bumpers.
  NetworkShape network() const {
    NetworkShape shape = kNetwork;
    shape.inputs = lasers() + 2;
    return shape;
  }
};

// The task a JSON document describes, every field checked (JsonFieldError
// naming the field's path). Absent fields keep their defaults; a relative
// "map" is taken from `base_dir`.
HardmazeTask hardmaze_task_from_json(const nlohmann::json& document, const std::string& base_dir);
// The document hardmaze_task_from_json reads back into the same task.
nlohmann::json hardmaze_task_json(const HardmazeTask& task);
// Reads and checks task file `path`, and the map it names (its size, the start
// pose free of walls). Throws std::invalid_argument, one line:
// "task file PATH: FIELD: problem".
HardmazeTask read_hardmaze_task_file(const std::string& path);

}  // namespace serene::hardmaze
