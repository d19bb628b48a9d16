#include "tasks/redarm/redarm_binding.hpp"

#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene {

namespace {

struct RedarmFlags {
  std::string reward_mode = "final";
};

}  // namespace

TaskBinding redarm_binding() {
  TaskBinding task;
  task.name = "redarm";
  task.default_episode_steps = redarm::kEpisodeSteps;
  task.add_options = [](CLI::App& app, PluginSettings& own) {
    app.add_option("--reward-mode", own.get<RedarmFlags>().reward_mode,
                   "final: reward from the end effector at the episode's end (the paper); "
                   "stop: only arms stopped by an illegal move are rewarded (the released code)")
        ->check(CLI::IsMember({"final", "stop"}))
        ->capture_default_str();
  };
  task.describe = [](const PluginSettings& own) {
    return nlohmann::json{{"reward_mode", own.value<RedarmFlags>().reward_mode},
                          {"reward_areas", reward_areas_json(redarm::kRewardAreas)}};
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    settings.at("reward_mode").get_to(own.get<RedarmFlags>().reward_mode);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    redarm::RedarmSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.reward_mode = redarm::parse_reward_mode(own.value<RedarmFlags>().reward_mode);
    return std::unique_ptr<BatchEvaluator>(new redarm::RedarmEvaluator(settings));
  };
  return task;
}

}  // namespace serene
