#include "tasks/redarm/redarm_binding.hpp"

#include "algorithms/bindings/named_option.hpp"
#include "experiment/task_file_option.hpp"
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
  task.add_options = [](CLI::App& app, PluginSettings& own) {
    add_named_option(app, "--reward-mode", own.get<RedarmFlags>().reward_mode, redarm::kRewardModes,
                     "final: reward from the end effector at the episode's end (the paper); "
                     "stop: only arms stopped by an illegal move are rewarded (the released code)");
    add_reward_area_task_file(app, own.get<RedarmFlags>().task_file);
  };
  task.describe = [](const PluginSettings& own) {
    const RedarmFlags flags = own.value<RedarmFlags>();
    nlohmann::json settings{{"reward_mode", name_of(redarm::kRewardModes, flags.reward_mode)},
                            {"reward_areas", reward_areas_json(flags.task_file.areas)}};
    describe_task_file(flags.task_file, settings);
    return settings;
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    own.get<RedarmFlags>().reward_mode = value_named(redarm::kRewardModes, settings.at("reward_mode"), "reward_mode");
    read_task_file_record(settings, own.get<RedarmFlags>().task_file);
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
