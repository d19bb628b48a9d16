#include "tasks/redarm/redarm_binding.hpp"

#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene {

namespace {

struct RedarmFlags {
  std::string reward_mode = "final";
};

}  // namespace

TaskBinding redarm_binding() {
  auto flags = std::make_shared<RedarmFlags>();
  TaskBinding task;
  task.name = "redarm";
  task.default_episode_steps = redarm::kEpisodeSteps;
  task.add_options = [flags](CLI::App& app) {
    app.add_option("--reward-mode", flags->reward_mode,
                   "final: reward from the end effector at the episode's end (the paper); "
                   "stop: only arms stopped by an illegal move are rewarded (the released code)")
        ->check(CLI::IsMember({"final", "stop"}))
        ->capture_default_str();
  };
  task.describe = [flags] {
    return nlohmann::json{{"reward_mode", flags->reward_mode}, {"reward_areas", reward_areas_json(redarm::kRewardAreas)}};
  };
  task.make_evaluator = [flags](const TaskRuntime& runtime) {
    redarm::RedarmSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.reward_mode = redarm::parse_reward_mode(flags->reward_mode);
    return std::unique_ptr<BatchEvaluator>(new redarm::RedarmEvaluator(settings));
  };
  return task;
}

}  // namespace serene
