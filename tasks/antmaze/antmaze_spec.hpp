#pragma once
// Constants of the ant maze (docs/spec.md §2.4, tests/data/README.md), named once. The
// physics itself (ant, walls, masses, options) is the MJCF model in assets/.
#include <vector>

#include "engine/network.hpp"
#include "engine/reward_areas.hpp"

namespace serene::antmaze {

constexpr int kPositions = 15;   // nq: the torso's free joint (3 + 4), 8 hinges
constexpr int kVelocities = 14;  // nv
constexpr int kMotors = 8;       // nu, in the controller's output order
constexpr int kObservationSize = kPositions + kVelocities;
inline constexpr NetworkShape kNetwork{kObservationSize, 10, 3, kMotors};

constexpr int kEpisodeSteps = 3000;
constexpr int kFrameSkip = 5;  // physics steps (0.005 s, RK4) per control step

// Observation and BD map the torso's world (x, y) to ((x - 5)/70, (y - 5)/70):
// the arena, centred at (5, 5), spans [-0.5, 0.5]^2.
constexpr double kArenaCentre = 5.0;
constexpr double kArenaSize = 70.0;
constexpr double kBdLower = -0.5;
constexpr double kBdUpper = 0.5;
inline double to_bd(double world) { return (world - kArenaCentre) / kArenaSize; }

// World units; the torso starts at (-25, -25).
inline const std::vector<RewardArea> kRewardAreas{{35.0, -25.0, 3.0}, {-25.0, 35.0, 3.0}};

// The original's reset noise: qpos + U(-0.1, 0.1), qvel + N(0, 0.1^2).
constexpr double kPositionNoise = 0.1;  // half-width of the uniform
constexpr double kVelocityNoise = 0.1;  // standard deviation

}  // namespace serene::antmaze
