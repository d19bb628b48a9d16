#pragma once
// The maze a run uses (--map): a P4 PBM the simulator can run faithfully.
#include <memory>
#include <string>

#include "tasks/hardmaze/maze_map.hpp"

namespace serene::hardmaze {

// Reads `path` and refuses, with std::runtime_error naming the file and the
// problem, a map the simulator would run without complaint but wrongly: any
// size but kMapPixels x kMapPixels (its collision disc and laser reach are
// in pixels of 3 world units), a map all wall, or one where the robot starts
// touching a wall.
std::shared_ptr<const MazeMap> read_maze_map(const std::string& path);

}  // namespace serene::hardmaze
