#pragma once
// Constants of Curling (docs/spec.md §2.2, tests/data/README.md, "Curling"), named once.
// The reference computed them in double (Python) and handed them to Box2D as
// float; they are written here the same way.
#include <vector>

#include "engine/network.hpp"
#include "engine/reward_areas.hpp"

namespace serene::curling {

constexpr double kTableSize = 3.0;
constexpr float kTableCentre = 1.5f;  // table frame origin, in world coordinates
constexpr float kTimeStep = static_cast<float>(1.0 / 60);
constexpr int kVelocityIterations = 100;
constexpr int kPositionIterations = 100;
constexpr int kEpisodeSteps = 500;

constexpr float kWallHalfThickness = 0.05f;
constexpr float kWallFriction = 0.2f;  // Box2D's default fixture

constexpr float kBallRadius = 0.15f;
constexpr float kBallDensity = 1.0f;
constexpr float kBallFriction = 0.9f;
constexpr float kBallRestitution = 0.9f;
constexpr float kBallLinearDamping = 1.1f;
constexpr float kBallAngularDamping = 2.0f;
constexpr float kBallStartX = 1.0f;  // world: table (-0.5, 0.2)
constexpr float kBallStartY = 1.7f;

constexpr float kLinkHalfWidth = 0.05f;
constexpr float kLinkHalfLength = 0.5f;
constexpr float kLinkFriction = 0.9f;
constexpr float kLink0Density = 5.0f;
constexpr float kLink1Density = 1.0f;
constexpr float kLink0CentreY = 0.5f;
inline const float kLink1CentreY = static_cast<float>(1 - 0.1 + 0.5);  // overlaps link 0 by 0.1
constexpr float kJoint1Y = 1.0f;
constexpr float kMaxMotorTorque = 100.0f;
// pybox2d's b2_pi is the float pi read back as a double.
constexpr double kBox2dPi = static_cast<double>(3.14159265359f);
inline const float kJoint0Limit = static_cast<float>(0.4 * kBox2dPi);
inline const float kJoint1Limit = static_cast<float>(kBox2dPi * 0.9);

inline const std::vector<RewardArea> kRewardAreas{{0.8, 0.8, 0.4}, {0.8, -0.8, 0.2}};

inline constexpr NetworkShape kNetwork{6, 5, 3, 2};
constexpr int kObservationSize = 6;  // ball x, y (table frame), joint angles, joint speeds
constexpr int kActionSize = 2;       // the two motor speeds
constexpr double kBdLower = -1.35;
constexpr double kBdUpper = 1.35;

// Motor speed for an output a: sign(a) * min(1, |a|) rad/s.
inline float motor_speed(double a) {
  const double magnitude = a < 0 ? -a : a;
  const double speed = magnitude < 1 ? magnitude : 1.0;
  return static_cast<float>(a < 0 ? -speed : (a > 0 ? speed : 0.0));
}

}  // namespace serene::curling
