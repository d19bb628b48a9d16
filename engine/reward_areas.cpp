#include "engine/reward_areas.hpp"

#include <cmath>

namespace serene {

RewardOutcome score_point(const std::vector<RewardArea>& areas, double x, double y) {
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const double dx = x - areas[i].x;
    const double dy = y - areas[i].y;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d <= areas[i].radius) return {(areas[i].radius - d) / areas[i].radius, static_cast<int>(i)};
  }
  return {0.0, -1};
}

bool is_possible_reward(double reward, int area) { return reward >= 0 && reward <= 1 && (area != -1 || reward == 0); }

}  // namespace serene
