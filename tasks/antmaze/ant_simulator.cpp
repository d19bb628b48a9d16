#include "tasks/antmaze/ant_simulator.hpp"

#include <stdexcept>

#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/mujoco_errors.hpp"

namespace serene::antmaze {

namespace {

// What one call_mujoco() works on.
struct EngineCall {
  const mjModel* model;
  mjData* data;
  const ResetNoise* noise;
};

mjData* make_data(const mjModel* model) {
  EngineCall call{model, nullptr, nullptr};
  call_mujoco([](void* context) {
    EngineCall& c = *static_cast<EngineCall*>(context);
    c.data = mj_makeData(c.model);
  }, &call);
  return call.data;
}

}  // namespace

AntSimulator::AntSimulator(const AntModel& model)
    : model_(model.compiled()), data_(make_data(model.compiled()), mj_deleteData) {
  if (!data_) throw std::runtime_error("MuJoCo could not allocate the ant's simulation data");
}

void AntSimulator::reset(const ResetNoise* noise) {
  EngineCall call{model_, data_.get(), noise};
  call_mujoco([](void* context) {
    const EngineCall& c = *static_cast<EngineCall*>(context);
    mj_resetData(c.model, c.data);
    if (c.noise) {
      for (int i = 0; i < kPositions; ++i) c.data->qpos[i] += c.noise->qpos[i];
      for (int i = 0; i < kVelocities; ++i) c.data->qvel[i] += c.noise->qvel[i];
    }
    mj_forward(c.model, c.data);
  }, &call);
}

void AntSimulator::observe(double* observation) const {
  const mjData& d = *data_;
  for (int i = 0; i < kPositions; ++i) observation[i] = d.qpos[i];
  for (int i = 0; i < kVelocities; ++i) observation[kPositions + i] = d.qvel[i];
  observation[0] = to_bd(d.qpos[0]);
  observation[1] = to_bd(d.qpos[1]);
}

void AntSimulator::step(const double* actions) {
  for (int i = 0; i < kMotors; ++i) data_->ctrl[i] = actions[i];
  EngineCall call{model_, data_.get(), nullptr};
  call_mujoco([](void* context) {
    const EngineCall& c = *static_cast<EngineCall*>(context);
    for (int k = 0; k < kFrameSkip; ++k) mj_step(c.model, c.data);
  }, &call);
}

bool AntSimulator::diverged() const {
  const mjWarningStat* warning = data_->warning;
  return warning[mjWARN_BADQPOS].number > 0 || warning[mjWARN_BADQVEL].number > 0 ||
         warning[mjWARN_BADQACC].number > 0 || warning[mjWARN_BADCTRL].number > 0;
}

}  // namespace serene::antmaze
