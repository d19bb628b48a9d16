#pragma once
// Box2D's position iterations, for the SoA physics.
#include "tasks/curling/soa_step_state.hpp"

namespace serene::curling::soa {

// Pushes the contacts that were touching at the start of the step (bit
// `slot` of `manifolds`; Box2D corrects only those, a fresh overlap is its
// time of impact's business) back to one slop of penetration (Baumgarte),
// and the joints back inside their limits, until all are within tolerance.
// `pose_cache` is the table's (soa_arm.hpp).
void correct_positions(Table& t, unsigned manifolds, double* pose_cache);

}  // namespace serene::curling::soa
