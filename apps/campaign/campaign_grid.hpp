#pragma once
// The grid of a campaign: which tasks, algorithms and seeds, at which budget
// per task, with which extra run flags. Parsed from serene_campaign's flags,
// recorded in DIR/campaign.json. Bad values throw std::invalid_argument with
// a message naming the flag.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace serene {

struct CampaignGrid {
  std::vector<std::string> tasks;
  std::vector<std::string> algorithms;
  std::vector<std::uint64_t> seeds;
  std::map<std::string, long> budgets;     // one per task of `tasks`
  std::vector<std::string> run_arguments;  // passed to every run, after "--"
  // Each task's settings under the run flags, as its runs' config.json has
  // them: the runs read a task file or a map again by its path, so a file
  // changed since it was recorded would put runs of two tasks in one campaign.
  std::map<std::string, nlohmann::json> task_settings;
};

// One run of the grid.
struct RunSpec {
  std::string task;
  std::string algorithm;
  std::uint64_t seed = 0;
  long budget = 0;
};

// "redarm ns seed 2", as the campaign's lines name a run.
std::string run_name(const RunSpec& run);

// "a,b,c" checked against `known` (no empty names, no repeats).
std::vector<std::string> parse_name_list(const std::string& flag, const std::string& text,
                                         const std::vector<std::string>& known);
// "1-5", "1,3,7" or a mix ("1-3,7"): ascending ranges, no repeats.
std::vector<std::uint64_t> parse_seeds(const std::string& text);
// "N" for every task, "task=N,..." per task, or both ("50000,antmaze=2000":
// the plain number is the default). Every task of `tasks` must get a budget;
// names must be among `known_tasks`.
std::map<std::string, long> parse_budgets(const std::string& text, const std::vector<std::string>& tasks,
                                          const std::vector<std::string>& known_tasks);
// Refuses the run flags the campaign sets itself (--out, --seed, ...).
void check_run_arguments(const std::vector<std::string>& arguments);

// The runs in a fixed order, task-major then algorithm then seed: the index
// of a run in this list is its identity for worker_share().
std::vector<RunSpec> expand(const CampaignGrid& grid);

nlohmann::json grid_json(const CampaignGrid& grid);
// Throws std::invalid_argument on a malformed record.
CampaignGrid grid_from_json(const nlohmann::json& record);

// The grid a campaign folder runs, given the one recorded in campaign.json and
// the one the command asks for. They must agree; with `extend`, the command
// may add tasks, algorithms or seeds (the result is the union, recorded
// order first), but budgets and task settings of recorded tasks and the run
// flags still must. A record from before task settings were kept takes the
// command's.
CampaignGrid reconcile(const CampaignGrid& recorded, const CampaignGrid& requested, bool extend);

}  // namespace serene
