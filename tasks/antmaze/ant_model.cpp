#include "tasks/antmaze/ant_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/asset_path.hpp"

#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/contact_pairs.hpp"
#include "tasks/antmaze/mujoco_errors.hpp"

namespace serene::antmaze {

namespace {

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

std::string default_model_path() { return find_asset("ant_maze.xml", SERENE_ANTMAZE_MODEL); }
std::string box_walls_model_path() {
  return find_asset("ant_maze_box_walls.xml", SERENE_ANTMAZE_BOX_WALLS_MODEL);
}

AntModel::AntModel(const std::string& path) : model_(nullptr, mj_deleteModel) {
  install_mujoco_handlers();
  char error[1024] = "";
  model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  if (!model_) throw std::runtime_error("cannot load ant model " + path + ": " + one_line(error));
  order_pairs_like_the_broadphase(*model_);
  const mjModel& m = *model_;
  if (m.nq != kPositions || m.nv != kVelocities || m.nu != kMotors)
    throw std::runtime_error("ant model " + path + ": expected " + std::to_string(kPositions) + " positions, " +
                             std::to_string(kVelocities) + " velocities and " + std::to_string(kMotors) +
                             " motors, got " + std::to_string(m.nq) + ", " + std::to_string(m.nv) + " and " +
                             std::to_string(m.nu));
  // The torso's (x, y) are read as qpos[0], qpos[1].
  if (m.njnt < 1 || m.jnt_type[0] != mjJNT_FREE || m.jnt_qposadr[0] != 0)
    throw std::runtime_error("ant model " + path + ": its first joint must be the torso's free joint");
}

}  // namespace serene::antmaze
