#include "tasks/hardmaze/hardmaze_binding.hpp"

#include <filesystem>

#include "experiment/files/content_hash.hpp"
#include "experiment/task/task_file_option.hpp"
#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/hardmaze/hardmaze_task.hpp"
#include "tasks/hardmaze/maze_map_file.hpp"

namespace serene {

namespace {

struct HardmazeFlags {
  // --map, or the map of a task file that names one (it replaces --map).
  std::string map_path = hardmaze::default_map_path();
  std::string task_file;  // --task-file as given; empty: the reference scene
  hardmaze::HardmazeTask task;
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
  task.settings = {
      path_setting({"--map", "", "map",
                    "Maze bitmap (binary PBM, P4), covering the 600 x 600 world (a task file's map replaces it)", ""},
                   in_plugin(&HardmazeFlags::map_path), "the shipped maze"),
      task_file_setting(
          "The maze, world size, start pose, lasers and reward areas",
          [](const std::string& path, PluginSettings& own) {
            HardmazeFlags& flags = own.get<HardmazeFlags>();
            flags.task = hardmaze::read_hardmaze_task_file(path);
            flags.task_file = path;
            // CLI11 sets --map before it reads this flag, whatever their order.
            if (!flags.task.map.empty()) flags.map_path = flags.task.map;
          },
          // The whole task, so --resume and serene_campaign rebuild it without the file.
          [](const PluginSettings& own) {
            const HardmazeFlags flags = own.value<HardmazeFlags>();
            if (flags.task_file.empty()) return nlohmann::json();
            return nlohmann::json{{"path", flags.task_file}, {"task", hardmaze::hardmaze_task_json(flags.task)}};
          },
          [](const nlohmann::json& record, PluginSettings& own) {
            HardmazeFlags& flags = own.get<HardmazeFlags>();
            flags.task_file.clear();
            flags.task = HardmazeFlags{}.task;
            if (record.is_null()) return;
            record.at("path").get_to(flags.task_file);
            flags.task = hardmaze::hardmaze_task_from_json(record.at("task"), "");
          }),
  };
  task.resolve = [](const PluginSettings& own, nlohmann::json& settings) {
    // Reward areas in BD units (world / size), for plots.
    const HardmazeFlags flags = own.value<HardmazeFlags>();
    settings["world_size"] = flags.task.world_size;
    settings["reward_areas"] = reward_areas_json(flags.task.reward_areas, 0.0, flags.task.world_size);
    if (!is_shipped_map(flags.map_path)) settings["map_hash"] = content_hash(flags.map_path);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    const HardmazeFlags flags = own.value<HardmazeFlags>();
    hardmaze::HardmazeSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.math = runtime.math;
    return std::unique_ptr<BatchEvaluator>(
        new hardmaze::HardmazeEvaluator(hardmaze::read_maze_map(flags.map_path, flags.task), flags.task, settings));
  };
  return task;
}

}  // namespace serene
