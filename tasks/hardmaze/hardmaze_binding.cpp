#include "tasks/hardmaze/hardmaze_binding.hpp"

#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/hardmaze/maze_map_file.hpp"

namespace serene {

namespace {

struct HardmazeFlags {
  std::string map_path = hardmaze::default_map_path();
};

}  // namespace

TaskBinding hardmaze_binding() {
  TaskBinding task;
  task.name = "hardmaze";
  task.default_episode_steps = hardmaze::kEpisodeSteps;
  task.add_options = [](CLI::App& app, PluginSettings& own) {
    app.add_option("--map", own.get<HardmazeFlags>().map_path, "Maze bitmap (binary PBM, P4), covering the 600 x 600 world")
        ->capture_default_str();
  };
  task.describe = [](const PluginSettings& own) {
    // Reward areas in BD units (world / 600), for plots; the map for backgrounds.
    return nlohmann::json{{"map", own.value<HardmazeFlags>().map_path},
                          {"world_size", hardmaze::kWorldSize},
                          {"reward_areas", reward_areas_json(hardmaze::kRewardAreas, 0.0, hardmaze::kWorldSize)}};
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    settings.at("map").get_to(own.get<HardmazeFlags>().map_path);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    hardmaze::HardmazeSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    return std::unique_ptr<BatchEvaluator>(
        new hardmaze::HardmazeEvaluator(hardmaze::read_maze_map(own.value<HardmazeFlags>().map_path), settings));
  };
  return task;
}

}  // namespace serene
