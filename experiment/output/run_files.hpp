#pragma once
// The text of the CSV files a run writes; their columns are an interface
// that plotting and campaign tools rely on.
#include <string>
#include <vector>

#include "algorithms/algorithm.hpp"
#include "algorithms/policy_set.hpp"
#include "experiment/metrics/run_metrics.hpp"

namespace serene {

// evaluations,coverage,coverage_exploration,uniformity,max_reward_area_<i>...,
// max_reward_archive_area_<i>...,qd_score,evals_exploration,evals_area_<i>...
// and, for an algorithm with phases (SERENE), evals_phase_<name>... at the end.
std::string metrics_csv(const std::vector<MetricsRow>& rows, int reward_areas,
                        const std::vector<std::string>& phase_names = {});
// An algorithm's own table: a header row of its columns, then its rows.
std::string table_csv(const NamedTable& table);
// g0..g<P-1>,bd_x,bd_y,reward,area,evaluation
std::string policies_csv(const PolicySet& policies);
// Replay mode's results, written a block at a time: the header row
// bd_x,bd_y,reward,area,<task final-state columns> (BD columns as for the
// archives), then each block's rows.
std::string replay_csv_header(std::size_t bd_dims, const std::vector<std::string>& state_columns);
std::string replay_csv_rows(const Evaluations& results);

}  // namespace serene
