#pragma once
// Constants of the 20-DoF redundant arm (docs/spec.md §2.3), named once.
#include <array>
#include <cmath>

#include "engine/network.hpp"
#include "engine/reward_areas.hpp"

namespace serene::redarm {

constexpr int kJoints = 20;
constexpr int kPoints = kJoints + 1;  // base included
constexpr double kSegmentLength = 1.0 / kJoints;
constexpr double kBaseX = 0.5;
constexpr double kBaseY = 0.5;
constexpr double kDt = 0.01;
constexpr int kSubSteps = 2;
constexpr int kEpisodeSteps = 100;
// |EE_new - EE_old| / 2 + v_19 above this is an illegal (too fast) move.
constexpr double kMaxEndEffectorSpeed = 1.0;
// Two joint points closer than this in L1 distance collide.
constexpr double kSelfCollisionDistance = 0.05 * 0.95;

struct Wall {
  double x, y, w, h;  // lower-left corner and size; the interior is illegal
};
// Written as the original computes them (.5-.5*0.02, 1-0.2).
inline const std::array<Wall, 4> kWalls{{
    {.5 - .5 * 0.02, 0.0, 0.02, 0.2},
    {.5 - .5 * 0.02, 1 - 0.2, 0.02, 0.2},
    {0.0, .5 - .5 * 0.02, 0.2, 0.02},
    {1 - 0.2, .5 - .5 * 0.02, 0.2, 0.02},
}};

inline const std::vector<RewardArea> kRewardAreas{
    {0.25, 0.25, 0.05}, {0.85, 0.85, 0.05}, {0.25, 0.90, 0.05}};

inline constexpr NetworkShape kNetwork{kJoints, 5, 2, kJoints};
constexpr double kBdLower = 0.0;
constexpr double kBdUpper = 1.0;

}  // namespace serene::redarm
