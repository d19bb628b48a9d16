#include "tasks/hardmaze/hardmaze_task.hpp"

#include <cmath>
#include <filesystem>

#include "engine/json_fields.hpp"
#include "engine/reward_area_fields.hpp"
#include "engine/task_file.hpp"
#include "tasks/hardmaze/maze_map_file.hpp"

namespace serene::hardmaze {

namespace {

// A world of a whole number of map pixels, and those a multiple of 8 (MazeMap).
constexpr double kWorldSizeStep = 8 * kWorldUnitsPerPixel;

}  // namespace

HardmazeTask hardmaze_task_from_json(const nlohmann::json& document, const std::string& base_dir) {
  JsonFields fields(document, "");
  HardmazeTask task;
  if (fields.has("map")) {
    const std::filesystem::path map = fields.text("map");
    task.map = (map.is_relative() && !base_dir.empty() ? std::filesystem::path(base_dir) / map : map)
                   .lexically_normal()
                   .string();
  }
  if (fields.has("world_size")) {
    task.world_size = fields.number("world_size", kWorldSizeStep, kMaxWorldSize);
    if (std::fmod(task.world_size, kWorldSizeStep) != 0)
      throw JsonFieldError("world_size: must be a multiple of " + std::to_string(static_cast<int>(kWorldSizeStep)) +
                           " (a map of world_size / 3 pixels, a multiple of 8)");
  }
  if (fields.has("start")) {
    JsonFields start = fields.object("start");
    task.start_x = start.number("x", 0.0, task.world_size);
    task.start_y = start.number("y", 0.0, task.world_size);
    if (start.has("theta_degrees")) task.start_theta_degrees = start.number("theta_degrees", -360.0, 360.0);
    start.refuse_unknown();
  }
  if (fields.has("laser_range")) task.laser_range = fields.number("laser_range", 0.0, kMaxLaserRange, /*low_open=*/true);
  if (fields.has("lasers")) {
    task.laser_angles_degrees.clear();
    for (JsonFields& laser : fields.objects("lasers", 1, kMaxLasers)) {
      task.laser_angles_degrees.push_back(laser.number("angle_degrees", -180.0, 180.0));
      laser.refuse_unknown();
    }
  }
  if (fields.has("reward_areas")) task.reward_areas = read_reward_areas(fields, "reward_areas", 0.0, task.world_size);
  fields.refuse_unknown();
  return task;
}

nlohmann::json hardmaze_task_json(const HardmazeTask& task) {
  nlohmann::json lasers = nlohmann::json::array();
  for (double angle : task.laser_angles_degrees) lasers.push_back({{"angle_degrees", angle}});
  nlohmann::json document{
      {"world_size", task.world_size},
      {"start", {{"x", task.start_x}, {"y", task.start_y}, {"theta_degrees", task.start_theta_degrees}}},
      {"laser_range", task.laser_range},
      {"lasers", lasers},
      {"reward_areas", reward_areas_to_json(task.reward_areas)}};
  if (!task.map.empty()) document["map"] = task.map;
  return document;
}

HardmazeTask read_hardmaze_task_file(const std::string& path) {
  return read_task_file(path, [](const nlohmann::json& document, const std::string& folder) {
    HardmazeTask task = hardmaze_task_from_json(document, folder);
    if (!task.map.empty()) {
      try {
        read_maze_map(task.map, task);
      } catch (const std::runtime_error& error) {
        throw JsonFieldError(std::string("map: ") + error.what());
      }
    }
    return task;
  });
}

}  // namespace serene::hardmaze
