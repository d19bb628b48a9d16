#include "tasks/curling/outcome_statistics.hpp"

#include <cmath>

#include "engine/bd_grid.hpp"
#include "tasks/curling/curling_spec.hpp"

namespace serene::curling {

namespace {

// Centre of a ball resting on a wall: 1.5 - 0.05 (wall) - 0.01 (skin) - 0.15 + a slop.
constexpr double kAgainstWall = 1.29;

std::vector<char> occupied_cells(const Evaluations& outcomes, const BdGrid& grid) {
  std::vector<char> occupied(grid.cell_count(), 0);
  for (std::size_t i = 0; i < outcomes.size(); ++i) occupied[grid.cell_of(&outcomes.bd[2 * i])] = 1;
  return occupied;
}

}  // namespace

OutcomeStatistics outcome_statistics(const Evaluations& outcomes, const ProblemInfo& problem) {
  OutcomeStatistics stats;
  const std::size_t n = outcomes.size();
  stats.episodes = n;
  stats.rewarded_share.assign(static_cast<std::size_t>(problem.reward_areas), 0.0);
  if (n == 0) return stats;
  const double start_x = static_cast<float>(kBallStartX - kTableCentre);
  const double start_y = static_cast<float>(kBallStartY - kTableCentre);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = outcomes.bd[2 * i], y = outcomes.bd[2 * i + 1];
    if (outcomes.area[i] >= 0) stats.rewarded_share[static_cast<std::size_t>(outcomes.area[i])] += 1.0 / n;
    if (x == start_x && y == start_y) stats.untouched_share += 1.0 / n;
    if (std::abs(x) >= kAgainstWall || std::abs(y) >= kAgainstWall) stats.wall_share += 1.0 / n;
  }
  const BdGrid grid(problem);
  double cells = 0;
  for (char c : occupied_cells(outcomes, grid)) cells += c;
  stats.coverage = cells / static_cast<double>(grid.cell_count());
  return stats;
}

double shared_cells(const Evaluations& a, const Evaluations& b, const ProblemInfo& problem) {
  const BdGrid grid(problem);
  const std::vector<char> in_a = occupied_cells(a, grid), in_b = occupied_cells(b, grid);
  double both = 0, either = 0;
  for (std::size_t c = 0; c < in_a.size(); ++c) {
    both += in_a[c] && in_b[c];
    either += in_a[c] || in_b[c];
  }
  return either > 0 ? both / either : 1.0;
}

}  // namespace serene::curling
