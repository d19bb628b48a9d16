// serene_curling: the 2-DoF arm pushing a ball, wired to the search algorithms.
#include "tasks/curling/curling_evaluator.hpp"
#include "tasks/experiment/task_binary.hpp"

int main(int argc, char** argv) {
  using namespace serene;
  std::string backend = "soa";
  TaskBinding task;
  task.name = "curling";
  task.default_episode_steps = curling::kEpisodeSteps;
  task.add_options = [&](CLI::App& app) {
    app.add_option("--backend", backend, "Physics: soa (hand-written, fast) or box2d (Box2D 2.4.1, the original setup)")
        ->check(CLI::IsMember({"soa", "box2d"}))
        ->capture_default_str();
  };
  task.describe = [&] {
    nlohmann::json areas = nlohmann::json::array();
    for (const RewardArea& area : curling::kRewardAreas) areas.push_back({area.x, area.y, area.radius});
    return nlohmann::json{{"backend", backend}, {"reward_areas", areas}};
  };
  task.make_evaluator = [&](const TaskRuntime& runtime) {
    curling::CurlingSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.backend = curling::parse_backend(backend);
    return std::unique_ptr<BatchEvaluator>(new curling::CurlingEvaluator(settings));
  };
  return run_task_binary(argc, argv, task);
}
