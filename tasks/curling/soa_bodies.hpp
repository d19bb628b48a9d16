#pragma once
// The scene's bodies as the SoA physics sees them: the ball, the arm's two
// links and their joint limits, the walls; sizes, masses and mixed material
// constants, from curling_spec.hpp.
#include <cmath>

#include "tasks/curling/curling_spec.hpp"
#include "tasks/curling/soa_tuning.hpp"

namespace serene::curling::soa {

inline constexpr double kStep = kTimeStep;
inline constexpr double kBallR = kBallRadius;
inline constexpr double kHalfWidth = kLinkHalfWidth;
inline constexpr double kBaseX = kTableCentre, kBaseY = 0.0;  // joint 0, the bottom wall's centre
inline constexpr double kJointSpacing = kJoint1Y;             // joint 0 to joint 1 along link 0
inline constexpr double kLink0Centre = kLink0CentreY;         // along link 0 from joint 0
inline const double kLink1Centre = static_cast<double>(kLink1CentreY) - kJoint1Y;  // along link 1 from joint 1
inline constexpr double kLinkLength = 2.0 * kLinkHalfLength;
// Axial extent of each link's core box, from its joint.
inline const double kAxialLow[2] = {kLink0Centre - kLinkHalfLength, kLink1Centre - kLinkHalfLength};
inline const double kAxialHigh[2] = {kLink0Centre + kLinkHalfLength, kLink1Centre + kLinkHalfLength};

inline constexpr double kBallMass = kBallDensity * kBox2dPi * kBallR * kBallR;
inline constexpr double kBallInertia = 0.5 * kBallMass * kBallR * kBallR;
// Multiplying by these saves a division in each of the solver's hot spots.
inline constexpr double kInvBallMass = 1.0 / kBallMass;
inline constexpr double kInvBallInertia = 1.0 / kBallInertia;
inline constexpr double kLinkMass[2] = {kLink0Density * 2 * kLinkHalfWidth * kLinkLength,
                                        kLink1Density * 2 * kLinkHalfWidth * kLinkLength};
// Box2D's box inertia about its centre (the skin adds no mass).
inline constexpr double kLinkInertia[2] = {
    kLinkMass[0] * (4.0 * kHalfWidth * kHalfWidth + kLinkLength * kLinkLength) / 12,
    kLinkMass[1] * (4.0 * kHalfWidth * kHalfWidth + kLinkLength * kLinkLength) / 12};
// Farthest core point of link 1 from joint 1, of link k from joint 0: bounds on how far a
// point moves per radian, for the time-of-impact search.
inline const double kLink1Reach = std::hypot(kAxialHigh[1], kHalfWidth);
inline const double kReachFromBase[2] = {std::hypot(kAxialHigh[0], kHalfWidth), kJointSpacing + kLink1Reach};
// Broad phase of ball against link: a ball centre farther than this from a
// link's centre is more than kFarSeparation from its skinned box (whose
// circumscribed circle has radius hypot(0.5, 0.05) + skin). That bound
// stands in for the separation: no contact, and the time-of-impact search
// advances from it safely (it only underestimates).
inline constexpr double kFarSeparation = 0.25;
inline const double kFarDistance = std::hypot(kLinkHalfLength, kHalfWidth) + kSkin + kBallR + kFarSeparation;

// Box2D mixes friction as sqrt(f1 f2) and restitution as max(r1, r2).
inline const double kBallLinkFriction = std::sqrt(double{kBallFriction} * kLinkFriction);
inline const double kBallWallFriction = std::sqrt(double{kBallFriction} * kWallFriction);
inline const double kLinkWallFriction = std::sqrt(double{kLinkFriction} * kWallFriction);
inline constexpr double kBallContactRestitution = kBallRestitution;  // max(ball 0.9, link or wall 0)

struct Limits {
  double lower, upper;
};
inline const Limits kLimits[2] = {{-kJoint0Limit, kJoint0Limit}, {-kJoint1Limit, kJoint1Limit}};

// The walls' inner faces as half-planes n.p >= offset (left, right, bottom, top).
struct Wall {
  double nx, ny, offset;
};
inline constexpr double kFaceLow = kWallHalfThickness, kFaceHigh = kTableSize - kWallHalfThickness;
inline constexpr Wall kWalls[4] = {{1, 0, kFaceLow}, {-1, 0, -kFaceHigh}, {0, 1, kFaceLow}, {0, -1, -kFaceHigh}};
// n.p for a point p: n is a signed unit axis, so one signed coordinate (the
// other product, 0 * y, would cost a multiply and an add and change nothing).
inline double along_normal(const Wall& w, double x, double y) { return w.nx != 0 ? w.nx * x : w.ny * y; }
// Link 1 can reach the left, right and bottom walls; link 0 reaches none but
// the bottom one, which its joint keeps it from colliding with.
inline constexpr int kLinkWalls = 3;

}  // namespace serene::curling::soa
