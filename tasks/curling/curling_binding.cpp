#include "tasks/curling/curling_binding.hpp"

#include "algorithms/bindings/named_option.hpp"
#include "experiment/task_file_option.hpp"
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
  task.add_options = [](CLI::App& app, PluginSettings& own) {
    add_named_option(app, "--backend", own.get<CurlingFlags>().backend, curling::kBackends,
                     "Physics: soa (hand-written, fast) or box2d (Box2D 2.4.1, the original setup)");
    add_reward_area_task_file(app, own.get<CurlingFlags>().task_file);
  };
  task.describe = [](const PluginSettings& own) {
    const CurlingFlags flags = own.value<CurlingFlags>();
    nlohmann::json settings{{"backend", name_of(curling::kBackends, flags.backend)},
                            {"reward_areas", reward_areas_json(flags.task_file.areas)},
                            {"walls", walls_json()}};
    describe_task_file(flags.task_file, settings);
    return settings;
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    own.get<CurlingFlags>().backend = value_named(curling::kBackends, settings.at("backend"), "backend");
    read_task_file_record(settings, own.get<CurlingFlags>().task_file);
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
