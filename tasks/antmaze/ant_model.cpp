#include "tasks/antmaze/ant_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/contact_pairs.hpp"

namespace serene::antmaze {

namespace {

// MuJoCo prints its warnings and appends them to MUJOCO_LOG.TXT in the
// working directory. The simulator reads them from mjData::warning instead
// and turns an unstable episode into an error.
void ignore_warning(const char*) {}

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

const char* default_model_path() { return SERENE_ANTMAZE_MODEL; }
const char* box_walls_model_path() { return SERENE_ANTMAZE_BOX_WALLS_MODEL; }

AntModel::AntModel(const std::string& path) : model_(nullptr, mj_deleteModel) {
  mju_user_warning = ignore_warning;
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
