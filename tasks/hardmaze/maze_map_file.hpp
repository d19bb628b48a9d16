#pragma once
// The maze a run uses (--map, or a task file's "map"): a P4 PBM the simulator
// can run faithfully.
#include <memory>
#include <string>

#include "tasks/hardmaze/hardmaze_task.hpp"
#include "tasks/hardmaze/maze_map.hpp"

namespace serene::hardmaze {

// Reads `path` and refuses, with std::runtime_error naming the file and the
// problem, a map the simulator would run without complaint but wrongly: any
// size but task.map_pixels() square (its collision disc and laser reach are
// in pixels of 3 world units), a map all wall, or one where the robot starts
// touching a wall.
std::shared_ptr<const MazeMap> read_maze_map(const std::string& path, const HardmazeTask& task = {});

}  // namespace serene::hardmaze
