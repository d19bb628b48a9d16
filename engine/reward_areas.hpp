#pragma once
// The reward rule shared by every task (docs/spec.md §1): the first area, in list
// order, whose centre lies within its radius of the final point pays
// (R - d)/R; elsewhere the reward is 0 and the area -1.
#include <vector>

namespace serene {

struct RewardArea {
  double x;
  double y;
  double radius;
};

struct RewardOutcome {
  double reward;
  int area;  // index into the area list, -1 for none
};

RewardOutcome score_point(const std::vector<RewardArea>& areas, double x, double y);

// Whether the rule above can give `reward` in `area` (an area of the list or
// -1): a reward in [0, 1], and 0 outside every area. Outcomes from outside
// (a checkpoint, a Python tell) are held to it: the metrics trust them.
bool is_possible_reward(double reward, int area);

}  // namespace serene
