#include "tasks/antmaze/antmaze_binding.hpp"

#include <mutex>

#include "algorithms/bindings/setting_kinds.hpp"
#include "tasks/antmaze/antmaze_evaluator.hpp"

namespace serene {

namespace {

struct AntmazeFlags {
  antmaze::Backend backend = antmaze::Backend::mujoco;
  std::string model_path = antmaze::default_model_path();
  bool reset_noise = true;
};

const NamedValues<bool> kResetNoise = {{"on", true}, {"off", false}};

}  // namespace

TaskBinding antmaze_binding() {
  TaskBinding task;
  task.name = "antmaze";
  task.default_episode_steps = antmaze::kEpisodeSteps;
  task.evaluator_uses_seed = true;  // the reset noise
  task.settings = {
      // Run folders from before the SoA backend ran on MuJoCo.
      absent_in_older_runs(choice_setting({"--backend", "", "backend",
                                           "Physics: mujoco (MuJoCo 2.2.2, the reference) or soa (the project's own, "
                                           "faster; docs/tasks/antmaze.md)",
                                           ""},
                                          in_plugin(&AntmazeFlags::backend), antmaze::kBackends)),
      path_setting({"--model", "", "model", "MJCF model of the ant in the maze", ""},
                   in_plugin(&AntmazeFlags::model_path), "the shipped model"),
      choice_setting({"--reset-noise", "", "reset_noise",
                      "on: every episode starts from qpos0 + U(-0.1, 0.1), velocity N(0, 0.1^2), drawn once from "
                      "--seed (the original); off: from qpos0 at rest",
                      ""},
                     in_plugin(&AntmazeFlags::reset_noise), kResetNoise),
  };
  task.resolve = [](const PluginSettings&, nlohmann::json& settings) {
    settings["frame_skip"] = antmaze::kFrameSkip;
    // Reward areas in BD units (to_bd's centre and scale), for plots.
    settings["reward_areas"] = reward_areas_json(antmaze::kRewardAreas, antmaze::kArenaCentre, antmaze::kArenaSize);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    const AntmazeFlags flags = own.value<AntmazeFlags>();
    antmaze::AntmazeSettings settings;
    settings.backend = flags.backend;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.math = runtime.math;
    settings.reset_noise = flags.reset_noise;
    settings.seed = runtime.seed;
    // MuJoCo's XML loader keeps the last parsed model in a global (for
    // mj_saveLastXML): runs side by side in serene_campaign load one at a time.
    static std::mutex loading;
    std::shared_ptr<const antmaze::AntModel> model;
    {
      const std::lock_guard<std::mutex> lock(loading);
      model = std::make_shared<const antmaze::AntModel>(flags.model_path);
    }
    return std::unique_ptr<BatchEvaluator>(new antmaze::AntmazeEvaluator(model, settings));
  };
  return task;
}

}  // namespace serene
