#pragma once
// A task file's "reward_areas": [{"x": .., "y": .., "radius": ..}, ...], the
// one reader every task uses, so the rule and its messages are the same.
#include <string>
#include <vector>

#include "engine/json_fields.hpp"
#include "engine/reward_areas.hpp"

namespace serene {

constexpr std::size_t kMaxRewardAreas = 64;

// 1 to kMaxRewardAreas areas, centres with both coordinates in [low, high],
// radius in (0, high - low].
std::vector<RewardArea> read_reward_areas(JsonFields& fields, const std::string& key, double low, double high);
nlohmann::json reward_areas_to_json(const std::vector<RewardArea>& areas);
// The areas of a task file that only sets them, {"reward_areas": [...]} (the arm's, Curling's).
std::vector<RewardArea> reward_area_task_from_json(const nlohmann::json& document, double low, double high);

}  // namespace serene
