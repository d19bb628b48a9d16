#pragma once
// Newton's step on the active set the sweeps have found: the rows strictly
// inside their bounds are solved together exactly, the others held at their
// bounds (a friction row at its bound follows its normal's impulse).
// Pinches and arms pressed against a wall couple their rows so strongly that
// sweeps alone crawl there.
#include "tasks/curling/soa_step_state.hpp"

namespace serene::curling::soa {

struct Solver;  // soa_contact_solver.hpp

// Taken only if every impulse stays within its bounds (returns whether it
// was), v then updated; Solver::converged then confirms it, or the sweeps go
// on from it. Active sets of more than 8 free rows (the benchmark's largest
// is 8) are left to the sweeps.
bool active_set_step(Solver& solver, Velocity& v);

}  // namespace serene::curling::soa
