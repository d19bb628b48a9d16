#pragma once
// Constants of HardMaze (docs/spec.md §2.1, tests/data/README.md), named once. Values that
// libfastsim keeps in float are float here, computed as it computes them. A task file
// (hardmaze_task.hpp) may change the scene's numbers; these are its defaults.
#include <cmath>
#include <vector>

#include "engine/network.hpp"
#include "engine/reward_areas.hpp"

namespace serene::hardmaze {

constexpr float kWorldSize = 600.0f;
constexpr int kMapPixels = 200;  // the maze bitmap is 200 x 200 pixels over the world
// World units a map pixel covers: the collision disc (3 pixels) and the laser
// reach in pixels hold only at this scale, so a world of another size has a
// map of world size / 3 pixels.
constexpr double kWorldUnitsPerPixel = kWorldSize / kMapPixels;
constexpr float kRobotRadius = 10.0f;
constexpr float kWheelBase = 2 * kRobotRadius;
constexpr float kStartX = 60.0f;
constexpr float kStartY = 450.0f;
// libfastsim's Settings: theta_degrees / 180.0 * M_PI, stored as float.
inline float degrees_to_radians(double degrees) { return static_cast<float>(degrees / 180.0 * M_PI); }
constexpr double kStartThetaDegrees = 45.0;
inline const float kStartTheta = degrees_to_radians(kStartThetaDegrees);
constexpr float kMaxWheelStep = 4.0f;  // actions are clipped to +-4 (a no-op for (-1, 1))

constexpr int kLasers = 3;
constexpr float kLaserRange = 100.0f;
// Laser angles: degrees / 180 * M_PI, stored as float; order +45, 0, -45.
constexpr double kLaserAngleDegrees[kLasers] = {45.0, 0.0, -45.0};
inline const float kLaserAngles[kLasers] = {degrees_to_radians(kLaserAngleDegrees[0]),
                                            degrees_to_radians(kLaserAngleDegrees[1]),
                                            degrees_to_radians(kLaserAngleDegrees[2])};

constexpr int kEpisodeSteps = 2000;
// Goals of the reference scene, in world units (y down), radius 50.
inline const std::vector<RewardArea> kRewardAreas{{60.0, 60.0, 50.0}, {100.0, 200.0, 50.0}};

// The controller for kLasers lasers; a task file's laser count sets the inputs.
inline constexpr NetworkShape kNetwork{kLasers + 2, 5, 2, 2};
constexpr int kObservationSize = kLasers + 2;  // lasers, left bumper, right bumper
constexpr double kBdLower = 0.0;
constexpr double kBdUpper = 1.0;

}  // namespace serene::hardmaze
