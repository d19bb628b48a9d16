#include "engine/reward_area_fields.hpp"

namespace serene {

std::vector<RewardArea> read_reward_areas(JsonFields& fields, const std::string& key, double low, double high) {
  std::vector<RewardArea> areas;
  for (JsonFields& area : fields.objects(key, 1, kMaxRewardAreas)) {
    const double x = area.number("x", low, high);
    const double y = area.number("y", low, high);
    areas.push_back({x, y, area.number("radius", 0.0, high - low, /*low_open=*/true)});
    area.refuse_unknown();
  }
  return areas;
}

nlohmann::json reward_areas_to_json(const std::vector<RewardArea>& areas) {
  nlohmann::json json = nlohmann::json::array();
  for (const RewardArea& area : areas) json.push_back({{"x", area.x}, {"y", area.y}, {"radius", area.radius}});
  return json;
}

std::vector<RewardArea> reward_area_task_from_json(const nlohmann::json& document, double low, double high) {
  JsonFields fields(document, "");
  std::vector<RewardArea> areas = read_reward_areas(fields, "reward_areas", low, high);
  fields.refuse_unknown();
  return areas;
}

}  // namespace serene
