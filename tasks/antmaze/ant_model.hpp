#pragma once
// The ant maze's compiled MuJoCo model: built once per run, shared read-only
// by every thread (each thread steps its own mjData, see ant_simulator.hpp).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace serene::antmaze {

// The model that ships with the project (assets/ant_maze.xml; installed: share/serene).
std::string default_model_path();
// The same maze with the original's geometry, every wall a box
// (assets/ant_maze_box_walls.xml): slower, for --model and comparisons.
std::string box_walls_model_path();

class AntModel {
 public:
  // Compiles an MJCF file. Throws std::runtime_error, in one line naming the
  // file, if MuJoCo rejects it or if it is not the task's ant: 15 positions
  // and 14 velocities (the torso's free joint first), 8 motors. Puts its
  // contact pairs, if any, in the broadphase's order (contact_pairs.hpp).
  explicit AntModel(const std::string& path);

  const mjModel* compiled() const { return model_.get(); }

 private:
  std::unique_ptr<mjModel, void (*)(mjModel*)> model_;
};

}  // namespace serene::antmaze
