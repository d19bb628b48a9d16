#pragma once
// The commonest steps of the arm's and the ball's islands, solved in closed
// form instead of by sweeps: each gives the sweeps' fixed point, and turns
// the step down (returns false, leaving the table and the warm start
// untouched) where it cannot.
#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_collide.hpp"
#include "tasks/curling/soa_rows.hpp"
#include "tasks/curling/soa_step_state.hpp"
#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling::soa {

// The step's joints alone (no contact): each joint goes to its motor speed,
// or to its limit's speculative bound if the motor would cross it. That is
// the solver's fixed point when a free joint's torque stays within the
// motor's and a limited joint's motor pulls towards its limit (its limit
// impulse then >= 0), and no deferred corner would close its gap.
bool joint_only(Table& t, const ArmMass& m, const double* motor, const DeferredCorners& deferred,
                WarmStart& store);

// The arm alone against one link 1 corner, with no limit within reach
// (arm_against_corner.hpp); turned down when no row state fits or a deferred
// corner would close its gap.
bool one_corner(Table& t, const ArmMass& m, const double* motor, const CornerRows& corner, const double* warm,
                const DeferredCorners& deferred, WarmStart& store);

// The ball alone against one wall: its normal row moves only the ball's
// speed along the normal (the contact point lies on it) and its friction row
// only the tangential speed and the spin, so each is solved exactly once,
// the normal first for the friction's bound. Never turned down.
void ball_on_one_wall(Velocity& v, const Contact& c, double bx, double by, int slot, WarmStart& store);

}  // namespace serene::curling::soa
