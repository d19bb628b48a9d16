#include "tasks/hardmaze/maze_map_file.hpp"

#include <algorithm>
#include <stdexcept>

#include "tasks/hardmaze/hardmaze_spec.hpp"
#include "tasks/hardmaze/robot_motion.hpp"

namespace serene::hardmaze {

std::shared_ptr<const MazeMap> read_maze_map(const std::string& path) {
  const PbmImage image = read_pbm(path);
  const auto fail = [&](const std::string& problem) { throw std::runtime_error("map " + path + ": " + problem); };
  if (image.width != kMapPixels || image.height != kMapPixels)
    fail("the maze must be " + std::to_string(kMapPixels) + " x " + std::to_string(kMapPixels) +
         " pixels over the 600 x 600 world, got " + std::to_string(image.width) + " x " +
         std::to_string(image.height));
  if (std::all_of(image.pixels.begin(), image.pixels.end(), [](std::uint8_t pixel) { return pixel != 0; }))
    fail("every pixel is a wall");
  auto map = std::make_shared<const MazeMap>(image, kWorldSize);
  if (check_collision(*map, kStartX, kStartY, kStartTheta).collided)
    fail("the robot's start (" + std::to_string(static_cast<int>(kStartX)) + ", " +
         std::to_string(static_cast<int>(kStartY)) + ", radius " + std::to_string(static_cast<int>(kRobotRadius)) +
         ") touches a wall");
  return map;
}

}  // namespace serene::hardmaze
