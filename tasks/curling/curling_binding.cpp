#include "tasks/curling/curling_binding.hpp"

#include "tasks/curling/curling_evaluator.hpp"

namespace serene {

namespace {

struct CurlingFlags {
  std::string backend = "soa";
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
    app.add_option("--backend", own.get<CurlingFlags>().backend,
                   "Physics: soa (hand-written, fast) or box2d (Box2D 2.4.1, the original setup)")
        ->check(CLI::IsMember({"soa", "box2d"}))
        ->capture_default_str();
  };
  task.describe = [](const PluginSettings& own) {
    return nlohmann::json{{"backend", own.value<CurlingFlags>().backend},
                          {"reward_areas", reward_areas_json(curling::kRewardAreas)},
                          {"walls", walls_json()}};
  };
  task.read = [](const nlohmann::json& settings, PluginSettings& own) {
    settings.at("backend").get_to(own.get<CurlingFlags>().backend);
  };
  task.make_evaluator = [](const TaskRuntime& runtime, const PluginSettings& own) {
    curling::CurlingSettings settings;
    settings.episode_steps = runtime.episode_steps;
    settings.threads = runtime.threads;
    settings.backend = curling::parse_backend(own.value<CurlingFlags>().backend);
    return std::unique_ptr<BatchEvaluator>(new curling::CurlingEvaluator(settings));
  };
  return task;
}

}  // namespace serene
