#pragma once
// Continuous collision of the ball, a bullet in Box2D's terms: the first time
// in a step it would sink to the impact depth (3 slops) into a wall or a
// link, it is put back there, the impact is solved against that body alone
// (a link cut from its joints, as in Box2D's time-of-impact sub-step, whose
// joints are not part of it), and the ball travels the rest of the step at
// its new velocity; up to kMaxImpactsPerStep times.
#include "tasks/curling/soa_step_state.hpp"

namespace serene::curling::soa {

// t: the table at the end of the step, before its impacts; `start`, where
// the step began, and `start_separations`, the ball's separation from each
// link there (soa_touches.hpp). `knock` gets the joint-speed offsets Box2D
// reports after the impacts knocked a link back (0 without).
void solve_time_of_impact(Table& t, const Table& start, const double* start_separations, double* pose_cache,
                          double* knock);

}  // namespace serene::curling::soa
