#include "apps/campaign/campaign_grid.hpp"

#include <algorithm>
#include <stdexcept>

#include "experiment/run/settings_differences.hpp"

namespace serene {

namespace {

// More seeds than this is a typo, not a campaign.
constexpr std::size_t kMaxSeeds = 10000;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    const auto end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A whole decimal number, digits only (no sign, no spaces, no exponent).
bool parse_digits(const std::string& text, unsigned long long& value) {
  if (text.empty() || text.size() > 18 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  value = std::stoull(text);
  return true;
}

long parse_budget_value(const std::string& where, const std::string& text) {
  unsigned long long value = 0;
  if (!parse_digits(text, value) || value == 0)
    throw std::invalid_argument("--budget: " + where + "'" + text + "' is not a positive number of evaluations");
  return static_cast<long>(value);
}

template <typename T>
std::vector<T> union_keeping_order(std::vector<T> first, const std::vector<T>& second) {
  for (const T& item : second)
    if (std::find(first.begin(), first.end(), item) == first.end()) first.push_back(item);
  return first;
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  std::vector<std::string> names;
  for (std::uint64_t seed : seeds) names.push_back(std::to_string(seed));
  return join(names);
}

std::string describe(const CampaignGrid& grid) {
  return "tasks " + join(grid.tasks) + "; algorithms " + join(grid.algorithms) + "; seeds " + seeds_text(grid.seeds);
}

// Seeds and budgets are whole numbers: get_to would cast a fraction, and a
// number past the integer's range (1e308) is undefined behaviour.
void require_whole_numbers(const nlohmann::json& numbers, const std::string& name) {
  for (const nlohmann::json& number : numbers)
    if (!number.is_number_integer())
      throw std::invalid_argument(name + " must be whole numbers (got " + number.dump() + ")");
}

}  // namespace

std::string run_name(const RunSpec& run) {
  return run.task + " " + run.algorithm + " seed " + std::to_string(run.seed);
}

std::vector<std::string> parse_name_list(const std::string& flag, const std::string& text,
                                         const std::vector<std::string>& known) {
  std::vector<std::string> names;
  for (const std::string& name : split(text, ',')) {
    if (name.empty()) throw std::invalid_argument(flag + ": empty name in '" + text + "'");
    if (!contains(known, name))
      throw std::invalid_argument(flag + ": unknown name '" + name + "' (choose from " + join(known) + ")");
    if (contains(names, name)) throw std::invalid_argument(flag + ": '" + name + "' is listed twice");
    names.push_back(name);
  }
  return names;
}

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  for (const std::string& item : split(text, ',')) {
    const auto dash = item.find('-');
    unsigned long long first = 0, last = 0;
    const bool valid = dash == std::string::npos
                           ? parse_digits(item, first) && parse_digits(item, last)
                           : parse_digits(item.substr(0, dash), first) && parse_digits(item.substr(dash + 1), last);
    if (!valid) throw std::invalid_argument("--seeds: '" + item + "' is not a seed or a range FIRST-LAST");
    if (last < first) throw std::invalid_argument("--seeds: range '" + item + "' ends before it starts");
    if (last - first >= kMaxSeeds || seeds.size() + (last - first) >= kMaxSeeds)
      throw std::invalid_argument("--seeds: more than " + std::to_string(kMaxSeeds) + " seeds");
    for (unsigned long long seed = first; seed <= last; ++seed) {
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
        throw std::invalid_argument("--seeds: seed " + std::to_string(seed) + " is listed twice");
      seeds.push_back(seed);
    }
  }
  return seeds;
}

std::map<std::string, long> parse_budgets(const std::string& text, const std::vector<std::string>& tasks,
                                          const std::vector<std::string>& known_tasks) {
  long fallback = 0;
  std::map<std::string, long> named;
  for (const std::string& item : split(text, ',')) {
    const auto equals = item.find('=');
    if (equals == std::string::npos) {
      if (fallback != 0) throw std::invalid_argument("--budget: two budgets without a task name");
      fallback = parse_budget_value("", item);
      continue;
    }
    const std::string task = item.substr(0, equals);
    if (!contains(known_tasks, task))
      throw std::invalid_argument("--budget: unknown task '" + task + "' (choose from " + join(known_tasks) + ")");
    if (named.count(task)) throw std::invalid_argument("--budget: task '" + task + "' has two budgets");
    named[task] = parse_budget_value(task + "=", item.substr(equals + 1));
  }
  std::map<std::string, long> budgets;
  for (const std::string& task : tasks) {
    const auto found = named.find(task);
    if (found == named.end() && fallback == 0)
      throw std::invalid_argument("--budget: no budget for task " + task + " (give N or " + task + "=N)");
    budgets[task] = found != named.end() ? found->second : fallback;
  }
  return budgets;
}

void check_run_arguments(const std::vector<std::string>& arguments) {
  static const std::vector<std::string> owned = {"--algo",  "--budget", "--seed",   "--threads",
                                                 "--out",   "--overwrite", "--quiet", "--eval",
                                                 "--resume", "--checkpoint-every"};
  for (const std::string& argument : arguments) {
    const std::string flag = argument.substr(0, argument.find('='));
    if (contains(owned, flag))
      throw std::invalid_argument("run flags after --: " + flag + " is set by the campaign itself");
  }
}

std::vector<RunSpec> expand(const CampaignGrid& grid) {
  std::vector<RunSpec> runs;
  for (const std::string& task : grid.tasks)
    for (const std::string& algorithm : grid.algorithms)
      for (std::uint64_t seed : grid.seeds) runs.push_back({task, algorithm, seed, grid.budgets.at(task)});
  return runs;
}

nlohmann::json grid_json(const CampaignGrid& grid) {
  return {{"tasks", grid.tasks},
          {"algorithms", grid.algorithms},
          {"seeds", grid.seeds},
          {"budgets", grid.budgets},
          {"run_arguments", grid.run_arguments},
          {"task_settings", grid.task_settings}};
}

CampaignGrid grid_from_json(const nlohmann::json& record) {
  try {
    CampaignGrid grid;
    record.at("tasks").get_to(grid.tasks);
    record.at("algorithms").get_to(grid.algorithms);
    require_whole_numbers(record.at("seeds"), "seeds");
    record.at("seeds").get_to(grid.seeds);
    require_whole_numbers(record.at("budgets"), "budgets");
    record.at("budgets").get_to(grid.budgets);
    record.at("run_arguments").get_to(grid.run_arguments);
    if (record.contains("task_settings")) record.at("task_settings").get_to(grid.task_settings);
    for (const std::string& task : grid.tasks)
      if (!grid.budgets.count(task)) throw std::invalid_argument("no budget for task " + task);
    return grid;
  } catch (const nlohmann::json::exception& error) {
    throw std::invalid_argument(error.what());
  }
}

CampaignGrid reconcile(const CampaignGrid& recorded, const CampaignGrid& requested, bool extend) {
  for (const auto& [task, budget] : requested.budgets) {
    const auto found = recorded.budgets.find(task);
    if (found != recorded.budgets.end() && found->second != budget)
      throw std::invalid_argument("campaign.json gives " + task + " a budget of " + std::to_string(found->second) +
                                  ", the command " + std::to_string(budget) + " (use another --out)");
  }
  if (recorded.run_arguments != requested.run_arguments)
    throw std::invalid_argument("campaign.json's run flags '" + join(recorded.run_arguments) +
                                "' differ from the command's '" + join(requested.run_arguments) + "'");
  for (const auto& [task, settings] : requested.task_settings) {
    const auto found = recorded.task_settings.find(task);
    if (found != recorded.task_settings.end() && found->second != settings)
      throw std::invalid_argument("campaign.json records other settings of task " + task +
                                  " than its files give now (use another --out): " +
                                  settings_differences(found->second, settings, "campaign.json", "now"));
  }
  CampaignGrid merged = recorded;
  for (const auto& [task, settings] : requested.task_settings) merged.task_settings.emplace(task, settings);
  const bool same = recorded.tasks == requested.tasks && recorded.algorithms == requested.algorithms &&
                    recorded.seeds == requested.seeds;
  if (same) return merged;
  if (!extend)
    throw std::invalid_argument("campaign.json's grid (" + describe(recorded) + ") differs from the command's (" +
                                describe(requested) + "); pass --extend to add runs to it");
  merged.tasks = union_keeping_order(recorded.tasks, requested.tasks);
  merged.algorithms = union_keeping_order(recorded.algorithms, requested.algorithms);
  merged.seeds = union_keeping_order(recorded.seeds, requested.seeds);
  for (const auto& [task, budget] : requested.budgets) merged.budgets.emplace(task, budget);
  return merged;
}

}  // namespace serene
