#pragma once
// The SoA physics' tuning: Box2D 2.4.1's constants that shape the outcome
// (b2_common.h), and the iteration counts and tolerances of our own solver.
#include <cmath>

namespace serene::curling::soa {

inline constexpr double kSlop = 0.005;                       // b2_linearSlop
inline constexpr double kSkin = 2 * kSlop;                   // b2_polygonRadius: every box is this much larger
inline constexpr double kBaumgarte = 0.2;                    // b2_baumgarte
inline constexpr double kMaxCorrection = 0.2;                // b2_maxLinearCorrection
inline constexpr double kRestitutionThreshold = 1.0;         // b2_velocityThreshold, m/s of approach
inline constexpr double kAngularSlop = 2.0 / 180.0 * M_PI;   // b2_angularSlop
inline constexpr double kMaxAngularCorrection = 8.0 / 180.0 * M_PI;
// b2TimeOfImpact stops a bullet where the cores are total radius - 3 slops
// apart, within a quarter slop.
inline constexpr double kImpactSeparation = -3 * kSlop;
inline constexpr double kImpactTolerance = 0.25 * kSlop;
// Joint space removes the joints' own rows, which is what needed Box2D's
// 100 iterations. At most 20 sweeps; the exact active-set steps
// (soa_active_set.hpp) make the solve converge in 2.5 on average (sweeps
// alone took 8).
inline constexpr int kSolverIterations = 20;
inline constexpr int kImpactIterations = 10;
// An iteration whose largest impulse change is below this (N s; the ball's
// momentum at 1.4 mm/s) ends the solve: resting and pinched contacts start
// from last step's impulses and stop after one or two iterations.
inline constexpr double kConverged = 1e-4;
// After which sweeps (bit k: sweep k, from 0) the solver tries an exact
// step on the active set: after the first, which has found the active set
// of most pinches, and once more after the third.
inline constexpr unsigned kActiveSetSweeps = 0b101;
inline constexpr int kMaxPositionIterations = 8;
inline constexpr int kMaxImpactsPerStep = 4;
inline constexpr int kMaxAdvancementSteps = 30;
// A link 1 corner moves at most 1.951 |dq0| + 0.902 |dq1| < 2.9 m/s at motor
// speeds, 0.048 m a step: wall contacts within this distance are speculative.
inline constexpr double kLinkSpeculativeMargin = 0.06;

}  // namespace serene::curling::soa
