#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "tasks/curling/arm_against_corner.hpp"

namespace serene::curling {
namespace {

constexpr double kCap = 100.0 / 60.0;  // 100 N m over one 1/60 s step

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1]; }

// A random instance shaped like the scene's: a positive definite inverse mass
// of the arm's magnitude, unit-scale Jacobians, speeds up to a few rad/s.
ArmCornerRows random_rows(std::mt19937_64& random, double friction) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ArmCornerRows rows;
  const double a = 2.0 + 8.0 * std::abs(u(random)), c = 4.0 + 30.0 * std::abs(u(random));
  const double b = 0.9 * u(random) * std::sqrt(a * c);
  rows.inverse_mass[0] = a, rows.inverse_mass[1] = b, rows.inverse_mass[2] = c;
  for (int k = 0; k < 2; ++k) {
    rows.free_speed[k] = 2.0 * u(random);
    rows.motor_speed[k] = u(random);
    rows.normal[k] = 1.5 * u(random);
    rows.tangent[k] = 1.5 * u(random);
  }
  rows.motor_cap = kCap;
  rows.normal_target = -0.3 * std::abs(u(random));
  rows.friction = friction;
  return rows;
}

// Projected Gauss-Seidel on the four rows (friction before normal, as the
// sweeps order them), from zero impulses until nothing moves: the reference.
ArmCornerSolution iterate(const ArmCornerRows& r) {
  const double* im = r.inverse_mass;
  const double unit[2][2] = {{1, 0}, {0, 1}};
  const double* jacobian[4] = {unit[0], unit[1], r.tangent, r.normal};
  double column[4][2], mass[4], impulse[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    column[k][0] = im[0] * jacobian[k][0] + im[1] * jacobian[k][1];
    column[k][1] = im[1] * jacobian[k][0] + im[2] * jacobian[k][1];
    mass[k] = 1.0 / dot(jacobian[k], column[k]);
  }
  const double target[4] = {r.motor_speed[0], r.motor_speed[1], 0.0, r.normal_target};
  double speed[2] = {r.free_speed[0], r.free_speed[1]};
  for (int sweep = 0; sweep < 200000; ++sweep) {
    double largest = 0.0;
    for (int k = 0; k < 4; ++k) {
      double lo = -kCap, hi = kCap;
      if (k == 2) hi = r.friction * impulse[3], lo = -hi;
      if (k == 3) lo = 0.0, hi = HUGE_VAL;
      const double next = std::clamp(impulse[k] + mass[k] * (target[k] - dot(jacobian[k], speed)), lo, hi);
      speed[0] += column[k][0] * (next - impulse[k]);
      speed[1] += column[k][1] * (next - impulse[k]);
      largest = std::max(largest, std::abs(next - impulse[k]));
      impulse[k] = next;
    }
    if (largest < 1e-15) break;
  }
  return {{speed[0], speed[1]}, {impulse[0], impulse[1]}, impulse[3], impulse[2]};
}

// The conditions that define the solution, checked from the outside.
void expect_solution(const ArmCornerRows& r, const ArmCornerSolution& s) {
  const double tol = 1e-9;
  const double* im = r.inverse_mass;
  // The speeds are the free speeds plus the impulses' effect.
  double p[2] = {s.motor_impulse[0] + r.tangent[0] * s.tangent_impulse + r.normal[0] * s.normal_impulse,
                 s.motor_impulse[1] + r.tangent[1] * s.tangent_impulse + r.normal[1] * s.normal_impulse};
  EXPECT_NEAR(s.speed[0], r.free_speed[0] + im[0] * p[0] + im[1] * p[1], tol);
  EXPECT_NEAR(s.speed[1], r.free_speed[1] + im[1] * p[0] + im[2] * p[1], tol);
  for (int k = 0; k < 2; ++k) {
    const double m = s.motor_impulse[k];
    EXPECT_LE(std::abs(m), r.motor_cap + tol);
    if (std::abs(m) < r.motor_cap - tol) {
      EXPECT_NEAR(s.speed[k], r.motor_speed[k], tol) << "a free motor holds its speed";
    }
    if (m >= r.motor_cap - tol) {
      EXPECT_LE(s.speed[k], r.motor_speed[k] + tol) << "a motor at +cap is short of its speed";
    }
    if (m <= -r.motor_cap + tol) {
      EXPECT_GE(s.speed[k], r.motor_speed[k] - tol);
    }
  }
  const double normal_speed = dot(r.normal, s.speed), tangent_speed = dot(r.tangent, s.speed);
  EXPECT_GE(s.normal_impulse, -tol);
  EXPECT_GE(normal_speed, r.normal_target - tol) << "the corner closes no more than its target";
  if (s.normal_impulse > tol) {
    EXPECT_NEAR(normal_speed, r.normal_target, tol) << "a pushing corner holds";
  }
  const double bound = r.friction * s.normal_impulse;
  EXPECT_LE(std::abs(s.tangent_impulse), bound + tol);
  if (std::abs(s.tangent_impulse) < bound - tol) {
    EXPECT_NEAR(tangent_speed, 0.0, tol) << "sticking";
  }
  if (bound > tol && s.tangent_impulse >= bound - tol) {
    EXPECT_LE(tangent_speed, tol) << "friction opposes the slide";
  }
  if (bound > tol && s.tangent_impulse <= -bound + tol) {
    EXPECT_GE(tangent_speed, -tol);
  }
}

TEST(CurlingArmAgainstCorner, FrictionlessSolutionsAreTheIteratedOnes) {
  // Without friction the solution is unique: the closed form must land on the
  // sweeps' fixed point, whatever state it starts from.
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 3000; ++trial) {
    const ArmCornerRows rows = random_rows(random, 0.0);
    const ArmCornerSolution reference = iterate(rows);
    const double last[4] = {trial % 3 == 0 ? kCap : 0.0, trial % 5 == 0 ? -kCap : 0.3, trial % 2 ? 1.0 : 0.0, 0.0};
    ArmCornerSolution solution;
    ASSERT_TRUE(solve_arm_against_corner(rows, last, solution)) << "trial " << trial;
    EXPECT_NEAR(solution.speed[0], reference.speed[0], 1e-9) << "trial " << trial;
    EXPECT_NEAR(solution.speed[1], reference.speed[1], 1e-9) << "trial " << trial;
    EXPECT_NEAR(solution.normal_impulse, reference.normal_impulse, 1e-9) << "trial " << trial;
  }
}

TEST(CurlingArmAgainstCorner, WithFrictionEverySolutionMeetsTheRowConditions) {
  std::mt19937_64 random(4);
  int found = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const ArmCornerRows rows = random_rows(random, 0.4243);  // the link-wall friction, sqrt(0.9 x 0.2)
    const double last[4] = {0.0, 0.0, 0.0, 0.0};
    ArmCornerSolution solution;
    if (!solve_arm_against_corner(rows, last, solution)) continue;
    ++found;
    expect_solution(rows, solution);
  }
  // Friction can leave more than one solution (the sweeps end elsewhere in
  // 48 of these), so the conditions are what is checked; every instance has one.
  EXPECT_EQ(found, 3000);
}

TEST(CurlingArmAgainstCorner, AnOpenCornerLeavesTheMotorsAlone) {
  ArmCornerRows rows{{4.0, -1.0, 20.0}, {0.2, -0.1}, {0.5, -0.8}, kCap, {1.0, 0.5}, -0.2, {-0.5, 1.0}, 0.4243};
  // The motors' speeds move the corner away from the wall (J_n dq = 0.1 >= -0.2).
  const double last[4] = {kCap, kCap, 1.0, 0.0};  // last step pressed: the guess is wrong
  ArmCornerSolution solution;
  ASSERT_TRUE(solve_arm_against_corner(rows, last, solution));
  EXPECT_DOUBLE_EQ(solution.speed[0], 0.5);
  EXPECT_DOUBLE_EQ(solution.speed[1], -0.8);
  EXPECT_EQ(solution.normal_impulse, 0.0);
  EXPECT_EQ(solution.tangent_impulse, 0.0);
  expect_solution(rows, solution);
}

TEST(CurlingArmAgainstCorner, AMotorDrivingIntoTheWallSaturatesAndTheCornerHolds) {
  // Joint 0 drives the corner straight into the wall (its normal speed is
  // dq0): it stops at the corner's target and pushes at full torque. Joint 1
  // moves the corner along the wall and its motor holds it still.
  ArmCornerRows rows{{4.0, 0.0, 20.0}, {0.0, 0.0}, {-1.0, 0.0}, kCap, {1.0, 0.0}, -0.05, {0.0, 1.0}, 0.4243};
  const double last[4] = {0.0, 0.0, 0.0, 0.0};
  ArmCornerSolution solution;
  ASSERT_TRUE(solve_arm_against_corner(rows, last, solution));
  EXPECT_NEAR(solution.speed[0], -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(solution.motor_impulse[0], -kCap);
  EXPECT_NEAR(solution.normal_impulse, kCap - 0.05 / 4.0, 1e-12);
  EXPECT_NEAR(solution.speed[1], 0.0, 1e-12);
  expect_solution(rows, solution);
}

}  // namespace
}  // namespace serene::curling
