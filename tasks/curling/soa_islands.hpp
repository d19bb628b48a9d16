#pragma once
// A step's velocity solve. The ball on a link couples every row: one
// sequential-impulse solve. Otherwise the arm and the ball are two islands
// in Box2D's terms, each solved alone, most steps in closed form
// (soa_closed_forms.hpp).
#include "tasks/curling/soa_arm.hpp"
#include "tasks/curling/soa_step_state.hpp"
#include "tasks/curling/soa_touches.hpp"
#include "tasks/curling/soa_warm_start.hpp"

namespace serene::curling::soa {

// t.v from the free motion to the velocities that satisfy the motors, the
// limits and the `touches`; `kept` is the table's warm-start block of last
// step, `store` takes this step's impulses.
void solve_velocities(Table& t, const ArmMass& m, const ArmPose& pose, const double* motor, const Touches& touches,
                      const double* kept, WarmStart& store);

}  // namespace serene::curling::soa
