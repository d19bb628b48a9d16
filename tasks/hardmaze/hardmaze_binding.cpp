#include "tasks/hardmaze/hardmaze_binding.hpp"

#include <filesystem>

#include "experiment/content_hash.hpp"
#include "experiment/task_file_option.hpp"
#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/hardmaze/hardmaze_task.hpp"
#include "tasks/hardmaze/maze_map_file.hpp"

namespace serene {

namespace {

struct HardmazeFlags {
  std::string map_path = hardmaze::default_map_path();
  std::string task_file;  // --task-file as given; empty: the reference scene
  hardmaze::HardmazeTask task;

  const std::string& map() const { return task.map.empty() ? map_path : task.map; }
};

// A map of one's own is read again, by its path, by --resume and by each run
// of a campaign: config.json records its content hash, so that a change since
// is a difference of settings (refused) rather than a run on two mazes. The
// shipped map is the build's, and its runs' config.json stays as it was.
bool is_shipped_map(const std::string& path) {
  std::error_code error;
  return std::filesystem::equivalent(path, hardmaze::default_map_path(), error);
}

}  // namespace

TaskBinding hardmaze_binding() {
  TaskBinding task;
  task.name = "hardmaze";
  task.default_episode_steps = hardmaze::kEpisodeSteps;
  task.add_options = [](CLI::App& app, PluginSettings& own) {
    app.add_option("--map", own.get<HardmazeFlags>().map_path,
                   "Maze bitmap (binary PBM, P4), covering the 600 x 600 world (a task file's map replaces it)")
        ->capture_default_str();
    HardmazeFlags& flags = own.get<HardmazeFlags>();
    add_task_file_option(app, "The maze, world size, start pose, lasers and reward areas", [&flags](const std::string& path) {
      flags.task = hardmaze::read_hardmaze_task_file(path);
      flags.task_file = path;
    });
  };
  task.describe = [](const PluginSettings& own) {
    // Reward areas in BD units (world / size), for plots; the map for backgrounds.
    const HardmazeFlags flags = own.value<HardmazeFlags>();
    nlohmann::json settings{{"map", flags.map()},
                            {"world_size", flags.task.world_size},
                            {"reward_areas", reward_areas_json(flags.task.reward_areas, 0.0, flags.task.world_size)}};
    if (!is_shipped_map(flags.map())) settings["map_hash"] = content_hash(flags.map());
    // The whole task, so --resume and serene_campaign rebuild it without the file.
    if (!flags.task_file.empty())
      settings["task_file"] = {{"path", flags.task_file}, {"task", hardmaze::hardmaze_task_json(flags.task)}};
    return settings;
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    HardmazeFlags& flags = own.get<HardmazeFlags>();
    settings.at("map").get_to(flags.map_path);
    if (settings.contains("task_file")) {
      settings.at("task_file").at("path").get_to(flags.task_file);
      flags.task = hardmaze::hardmaze_task_from_json(settings.at("task_file").at("task"), "");
    }
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    const HardmazeFlags flags = own.value<HardmazeFlags>();
    hardmaze::HardmazeSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.math = runtime.math;
    return std::unique_ptr<BatchEvaluator>(
        new hardmaze::HardmazeEvaluator(hardmaze::read_maze_map(flags.map(), flags.task), flags.task, settings));
  };
  return task;
}

}  // namespace serene
