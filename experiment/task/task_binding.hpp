#pragma once
// A task as the experiment harness sees it: its name and episode length, its
// own settings (whose entries make its flags and its part of config.json),
// and how to build its evaluator. Its
// settings live in the run's PluginSettings, so a binding holds no state and
// runs side by side (serene_campaign) never share any.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/bindings/settings_schema.hpp"
#include "engine/evaluation.hpp"
#include "engine/math_mode.hpp"
#include "engine/plugin_settings.hpp"
#include "engine/reward_areas.hpp"

namespace serene {

// Settings the driver resolves for every task.
struct TaskRuntime {
  int threads = 1;
  int episode_steps = 0;
  std::uint64_t seed = 1;  // --seed, for tasks with random draws of their own
  MathMode math = MathMode::exact;  // --math
};

struct TaskBinding {
  std::string name;  // "redarm": the binary is serene_<name>
  int default_episode_steps = 0;
  // Its BD's dimensions, as its evaluator's problem() has them: --resume
  // reads the checkpoint before the evaluator exists.
  std::size_t bd_dims = 2;
  // Whether its evaluator draws from --seed (TaskRuntime::seed), so that a
  // replay (--eval) takes --seed too.
  bool evaluator_uses_seed = false;
  // Its own settings: their flags, checks and config.json record (settings_schema.hpp).
  SettingsSchema<PluginSettings> settings;
  // What config.json's "task_settings" records beside the settings: the task's
  // constants and what follows from its settings (reward areas, walls, a map's
  // hash), for plots and for the resume comparison.
  std::function<void(const PluginSettings& own, nlohmann::json& task_settings)> resolve =
      [](const PluginSettings&, nlohmann::json&) {};
  // Builds the evaluator; may throw std::invalid_argument on bad task flags.
  std::function<std::unique_ptr<BatchEvaluator>(const TaskRuntime& runtime, const PluginSettings& own)> make_evaluator;
};

// config.json's "task_settings": the settings, then what `resolve` adds.
nlohmann::json describe_task_settings(const TaskBinding& task, const PluginSettings& own);
// Sets the task's settings in `own` (in place: flags stay bound) to those of a "task_settings" record.
void read_task_settings(const TaskBinding& task, const nlohmann::json& task_settings, PluginSettings& own);

// A task's reward areas for config.json (plots draw them over the BD): each
// [x, y, radius] in BD units, (world - centre) / scale for the centre and
// (radius / scale) for the radius.
nlohmann::json reward_areas_json(const std::vector<RewardArea>& areas, double centre = 0.0, double scale = 1.0);

}  // namespace serene
