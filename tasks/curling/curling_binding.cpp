#include "tasks/curling/curling_binding.hpp"

#include "experiment/task/task_file_option.hpp"
#include "tasks/curling/curling_evaluator.hpp"

namespace serene {

namespace {

struct CurlingFlags {
  curling::Backend backend = curling::Backend::soa;
  RewardAreaTaskFile task_file{"", curling::kRewardAreas, curling::kBdLower, curling::kBdUpper};
};

// The four walls as [x_min, y_min, x_max, y_max] in the table frame (BD
// units), for plots: boxes centred on the table's edges.
nlohmann::json walls_json() {
  const double half = curling::kTableSize / 2, thick = curling::kWallHalfThickness;
  return nlohmann::json::array({{-half - thick, -half, -half + thick, half},
                                {half - thick, -half, half + thick, half},
                                {-half, half - thick, half, half + thick},
                                {-half, -half - thick, half, -half + thick}});
}

}  // namespace

TaskBinding curling_binding() {
  TaskBinding task;
  task.name = "curling";
  task.default_episode_steps = curling::kEpisodeSteps;
  task.settings = {
      choice_setting({"--backend", "", "backend",
                      "Physics: soa (hand-written, fast) or box2d (Box2D 2.4.1, the original setup)", ""},
                     in_plugin(&CurlingFlags::backend), curling::kBackends),
      reward_area_task_file_setting(in_plugin(&CurlingFlags::task_file)),
  };
  task.resolve = [](const PluginSettings& own, nlohmann::json& settings) {
    settings["reward_areas"] = reward_areas_json(own.value<CurlingFlags>().task_file.areas);
    settings["walls"] = walls_json();
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    curling::CurlingSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.math = runtime.math;
    settings.backend = own.value<CurlingFlags>().backend;
    settings.reward_areas = own.value<CurlingFlags>().task_file.areas;
    return std::unique_ptr<BatchEvaluator>(new curling::CurlingEvaluator(settings));
  };
  return task;
}

}  // namespace serene
