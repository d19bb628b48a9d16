#include "tasks/curling/curling_binding.hpp"

#include "algorithms/bindings/named_option.hpp"
#include "tasks/curling/curling_evaluator.hpp"

namespace serene {

namespace {

struct CurlingFlags {
  curling::Backend backend = curling::Backend::soa;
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
  };
  task.describe = [](const PluginSettings& own) {
    return nlohmann::json{{"backend", name_of(curling::kBackends, own.value<CurlingFlags>().backend)},
                          {"reward_areas", reward_areas_json(curling::kRewardAreas)},
                          {"walls", walls_json()}};
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    own.get<CurlingFlags>().backend = value_named(curling::kBackends, settings.at("backend"), "backend");
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    curling::CurlingSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.backend = own.value<CurlingFlags>().backend;
    return std::unique_ptr<BatchEvaluator>(new curling::CurlingEvaluator(settings));
  };
  return task;
}

}  // namespace serene
