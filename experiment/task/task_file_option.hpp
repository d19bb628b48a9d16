#pragma once
// --task-file FILE.json, one setting of every task binary but the ant maze's
// (docs/task_files.md).
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/bindings/setting_kinds.hpp"
#include "engine/reward_areas.hpp"

namespace serene {

// --task-file: `load` reads and checks the file when the flag is parsed (its
// std::invalid_argument becomes the flag's one-line error, exit code 2, docs/cli.md
// "Errors"); `record` gives config.json's "task_file" record, {"path", "task"}
// (null without a file), which `read` takes back (null: no file).
Setting<PluginSettings> task_file_setting(const std::string& what,
                                          std::function<void(const std::string& path, PluginSettings& own)> load,
                                          std::function<nlohmann::json(const PluginSettings& own)> record,
                                          std::function<void(const nlohmann::json& record, PluginSettings& own)> read);

// The task file of a task whose file sets only its reward areas (the arm, Curling).
struct RewardAreaTaskFile {
  std::string path;  // as given; empty: no task file
  std::vector<RewardArea> areas;  // the task's own until a file is read
  double low, high;  // the box the centres must lie in: the task's BD bounds
};

Setting<PluginSettings> reward_area_task_file_setting(const Place<PluginSettings, RewardAreaTaskFile>& place);

}  // namespace serene
