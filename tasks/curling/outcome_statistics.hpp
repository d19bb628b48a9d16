#pragma once
// What the experiment sees of a set of Curling episodes: where the balls
// end. The SoA backend is judged against Box2D on these figures.
#include <vector>

#include "engine/evaluation.hpp"

namespace serene::curling {

struct OutcomeStatistics {
  std::size_t episodes = 0;
  std::vector<double> rewarded_share;  // per reward area
  double coverage = 0;                 // share of the 50 x 50 BD cells holding a final ball
  double untouched_share = 0;          // balls still at the start
  double wall_share = 0;               // balls ending against a wall, |x| or |y| >= 1.29
};

OutcomeStatistics outcome_statistics(const Evaluations& outcomes, const ProblemInfo& problem);

// Share of the cells either set occupies that both occupy (1: the same cells).
double shared_cells(const Evaluations& a, const Evaluations& b, const ProblemInfo& problem);

}  // namespace serene::curling
