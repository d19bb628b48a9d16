#include "tasks/hardmaze/maze_map_file.hpp"

#include <algorithm>
#include <stdexcept>

#include "tasks/hardmaze/robot_motion.hpp"

namespace serene::hardmaze {

namespace {

std::string whole(double v) { return std::to_string(static_cast<long long>(v)); }

}  // namespace

std::shared_ptr<const MazeMap> read_maze_map(const std::string& path, const HardmazeTask& task) {
  const PbmImage image = read_pbm(path);
  const auto fail = [&](const std::string& problem) { throw std::runtime_error("map " + path + ": " + problem); };
  const int pixels = task.map_pixels();
  if (image.width != pixels || image.height != pixels)
    fail("the maze must be " + std::to_string(pixels) + " x " + std::to_string(pixels) + " pixels over the " +
         whole(task.world_size) + " x " + whole(task.world_size) + " world, got " + std::to_string(image.width) +
         " x " + std::to_string(image.height));
  if (std::all_of(image.pixels.begin(), image.pixels.end(), [](std::uint8_t pixel) { return pixel != 0; }))
    fail("every pixel is a wall");
  auto map = std::make_shared<const MazeMap>(image, static_cast<float>(task.world_size));
  if (check_collision(*map, static_cast<float>(task.start_x), static_cast<float>(task.start_y),
                      degrees_to_radians(task.start_theta_degrees))
          .collided)
    fail("the robot's start (" + whole(task.start_x) + ", " + whole(task.start_y) + ", radius " +
         whole(kRobotRadius) + ") touches a wall");
  return map;
}

}  // namespace serene::hardmaze
