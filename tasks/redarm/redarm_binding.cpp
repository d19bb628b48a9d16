#include "tasks/redarm/redarm_binding.hpp"

#include "experiment/task/task_file_option.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene {

namespace {

struct RedarmFlags {
  redarm::RewardMode reward_mode = redarm::RewardMode::final;
  RewardAreaTaskFile task_file{"", redarm::kRewardAreas, redarm::kBdLower, redarm::kBdUpper};
};

}  // namespace

TaskBinding redarm_binding() {
  TaskBinding task;
  task.name = "redarm";
  task.default_episode_steps = redarm::kEpisodeSteps;
  task.settings = {
      choice_setting({"--reward-mode", "", "reward_mode",
                      "final: reward from the end effector at the episode's end (the paper); "
                      "stop: only arms stopped by an illegal move are rewarded (the released code)",
                      ""},
                     in_plugin(&RedarmFlags::reward_mode), redarm::kRewardModes),
      reward_area_task_file_setting(in_plugin(&RedarmFlags::task_file)),
  };
  task.resolve = [](const PluginSettings& own, nlohmann::json& settings) {
    settings["reward_areas"] = reward_areas_json(own.value<RedarmFlags>().task_file.areas);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    redarm::RedarmSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.math = runtime.math;
    settings.reward_mode = own.value<RedarmFlags>().reward_mode;
    settings.reward_areas = own.value<RedarmFlags>().task_file.areas;
    return std::unique_ptr<BatchEvaluator>(new redarm::RedarmEvaluator(settings));
  };
  return task;
}

}  // namespace serene
