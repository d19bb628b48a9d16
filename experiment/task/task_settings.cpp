#include "experiment/task/task_binding.hpp"

namespace serene {

nlohmann::json describe_task_settings(const TaskBinding& task, const PluginSettings& own) {
  nlohmann::json task_settings = nlohmann::json::object();
  write_settings(task.settings, own, task_settings);
  task.resolve(own, task_settings);
  return task_settings;
}

void read_task_settings(const TaskBinding& task, const nlohmann::json& task_settings, PluginSettings& own) {
  read_settings(task.settings, task_settings, own);
}

nlohmann::json reward_areas_json(const std::vector<RewardArea>& areas, double centre, double scale) {
  nlohmann::json json = nlohmann::json::array();
  for (const RewardArea& area : areas)
    json.push_back({(area.x - centre) / scale, (area.y - centre) / scale, area.radius / scale});
  return json;
}

}  // namespace serene
