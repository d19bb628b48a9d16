#include "tasks/curling/arm_against_corner.hpp"

#include <cmath>

namespace serene::curling {

namespace {

// Rounding slack of the state checks, in rad/s and N m s: a row exactly at
// its target or bound must not be turned down for the last bit.
constexpr double kSlack = 1e-12;

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1]; }

// A row state: each motor -1 (impulse at -cap), 0 (held at its speed) or +1;
// the corner one of these.
enum CornerState { apart, stuck, sliding_low, sliding_high };  // sliding: friction at -mu or +mu x normal

class StateTrial {
 public:
  explicit StateTrial(const ArmCornerRows& rows) : rows_(rows) {
    const double* im = rows.inverse_mass;
    motor_column_[0][0] = im[0], motor_column_[0][1] = im[1];
    motor_column_[1][0] = im[1], motor_column_[1][1] = im[2];
    tangent_column_[0] = im[0] * rows.tangent[0] + im[1] * rows.tangent[1];
    tangent_column_[1] = im[1] * rows.tangent[0] + im[2] * rows.tangent[1];
    normal_column_[0] = im[0] * rows.normal[0] + im[1] * rows.normal[1];
    normal_column_[1] = im[1] * rows.normal[0] + im[2] * rows.normal[1];
  }

  // The solution if the rows are in these states, else false.
  bool fits(const int* motor_state, CornerState corner, ArmCornerSolution& out) const {
    const ArmCornerRows& r = rows_;
    const double unit[2][2] = {{1, 0}, {0, 1}};
    const double slide = corner == sliding_low ? -r.friction : (corner == sliding_high ? r.friction : 0.0);
    double base[2] = {r.free_speed[0], r.free_speed[1]};
    // The held rows: each an unknown impulse, its column M^-1 J^T (a sliding
    // normal's carries its friction) and its equation J dq = target.
    const double* column[2];
    const double* equation[2];
    double target[2], sliding_normal[2];
    double impulse[4] = {motor_state[0] * r.motor_cap, motor_state[1] * r.motor_cap, 0.0, 0.0};  // motors, normal, tangent
    int unknown[2];
    int held = 0;
    for (int k = 0; k < 2; ++k) {
      if (motor_state[k] == 0) {
        column[held] = motor_column_[k], equation[held] = unit[k], target[held] = r.motor_speed[k];
        unknown[held++] = k;
        continue;
      }
      base[0] += motor_column_[k][0] * impulse[k];
      base[1] += motor_column_[k][1] * impulse[k];
    }
    if (corner != apart) {
      if (held + (corner == stuck ? 2 : 1) > 2) return false;  // more rows held than dimensions
      if (corner == stuck) {
        column[held] = tangent_column_, equation[held] = r.tangent, target[held] = 0.0;
        unknown[held++] = 3;
      }
      sliding_normal[0] = normal_column_[0] + slide * tangent_column_[0];
      sliding_normal[1] = normal_column_[1] + slide * tangent_column_[1];
      column[held] = sliding_normal, equation[held] = r.normal, target[held] = r.normal_target;
      unknown[held++] = 2;
    }
    double rhs[2];
    for (int e = 0; e < held; ++e) rhs[e] = target[e] - dot(equation[e], base);
    if (held == 1) {
      const double a = dot(equation[0], column[0]);
      if (!(a > 0.0)) return false;
      impulse[unknown[0]] = rhs[0] / a;
    } else if (held == 2) {
      const double a00 = dot(equation[0], column[0]), a01 = dot(equation[0], column[1]);
      const double a10 = dot(equation[1], column[0]), a11 = dot(equation[1], column[1]);
      const double det = a00 * a11 - a01 * a10;
      if (!(std::abs(det) > 1e-12 * std::abs(a00 * a11))) return false;  // the two rows hold the same direction
      impulse[unknown[0]] = (rhs[0] * a11 - a01 * rhs[1]) / det;
      impulse[unknown[1]] = (a00 * rhs[1] - a10 * rhs[0]) / det;
    }
    if (slide != 0.0) impulse[3] = slide * impulse[2];
    double speed[2] = {base[0], base[1]};
    for (int e = 0; e < held; ++e) {
      speed[0] += column[e][0] * impulse[unknown[e]];
      speed[1] += column[e][1] * impulse[unknown[e]];
    }
    // Free impulses within their bounds; rows at a bound pushed there: a
    // motor at +cap still short of its speed, friction at +mu with the
    // corner sliding the negative way, an apart corner not closing past its target.
    for (int k = 0; k < 2; ++k) {
      if (motor_state[k] == 0 && !(std::abs(impulse[k]) <= r.motor_cap + kSlack)) return false;
      if (motor_state[k] * (r.motor_speed[k] - speed[k]) < -kSlack) return false;
    }
    if (corner == apart && !(dot(r.normal, speed) >= r.normal_target - kSlack)) return false;
    if (corner != apart && !(impulse[2] >= -kSlack)) return false;
    if (corner == stuck && !(std::abs(impulse[3]) <= r.friction * impulse[2] + kSlack)) return false;
    if (slide * dot(r.tangent, speed) > kSlack) return false;
    out.speed[0] = speed[0], out.speed[1] = speed[1];
    out.motor_impulse[0] = impulse[0], out.motor_impulse[1] = impulse[1];
    out.normal_impulse = impulse[2], out.tangent_impulse = impulse[3];
    return true;
  }

 private:
  const ArmCornerRows& rows_;
  double motor_column_[2][2], tangent_column_[2], normal_column_[2];
};

}  // namespace

bool solve_arm_against_corner(const ArmCornerRows& rows, const double* last, ArmCornerSolution& out) {
  const StateTrial trial(rows);
  int last_motor[2];
  for (int k = 0; k < 2; ++k)
    last_motor[k] = last[k] >= rows.motor_cap ? 1 : (last[k] <= -rows.motor_cap ? -1 : 0);
  const double bound = rows.friction * last[2];
  const CornerState last_corner =
      !(last[2] > 0.0) ? apart : (last[3] <= -bound ? sliding_low : (last[3] >= bound ? sliding_high : stuck));
  // Most steps keep last step's state.
  if (trial.fits(last_motor, last_corner, out)) return true;
  for (int corner = apart; corner <= sliding_high; ++corner)
    for (int m0 = -1; m0 <= 1; ++m0)
      for (int m1 = -1; m1 <= 1; ++m1) {
        const int motor_state[2] = {m0, m1};
        if (corner == last_corner && m0 == last_motor[0] && m1 == last_motor[1]) continue;
        if (trial.fits(motor_state, static_cast<CornerState>(corner), out)) return true;
      }
  return false;
}

}  // namespace serene::curling
