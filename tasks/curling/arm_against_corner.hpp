#pragma once
// The SoA arm's contact solve in its commonest case, link 1 pressed against a
// wall by one corner with no joint limit within reach: four constraint rows
// (the two motors, the corner's friction and normal) in the arm's two joint
// speeds, solved exactly instead of by sweeps.
//
// Each row either holds its velocity target with its impulse free, or its
// impulse sits at a bound. In two dimensions at most two rows can hold, so
// the solution is one of a few dozen row states: they are tried in turn,
// last step's first, and the first whose free impulses stay within their
// bounds and whose rows at a bound are pushed there by their velocity is it.
// That is a fixed point of the sequential-impulse sweeps: the one they
// converge to whenever there is only one (always without friction).

namespace serene::curling {

struct ArmCornerRows {
  double inverse_mass[3];  // the arm's M^-1: (0,0), (0,1) = (1,0), (1,1)
  double free_speed[2];    // joint speeds before any impulse of this step
  double motor_speed[2];   // the motors' targets
  double motor_cap;        // largest motor impulse, either way
  double normal[2];        // the corner's normal row, J dq >= normal_target
  double normal_target;
  double tangent[2];       // its friction row, J dq = 0 unless sliding
  double friction;         // mu: |tangent impulse| <= mu x normal impulse
};

struct ArmCornerSolution {
  double speed[2];
  double motor_impulse[2];
  double normal_impulse, tangent_impulse;
};

// `last` holds last step's impulses [motor 0, motor 1, normal, tangent], the
// first state tried. False when no state fits (a degenerate geometry): the
// caller then iterates.
bool solve_arm_against_corner(const ArmCornerRows& rows, const double* last, ArmCornerSolution& out);

}  // namespace serene::curling
