#pragma once
// --task-file FILE.json, one flag for every task binary (docs/task_files.md).
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/reward_areas.hpp"

namespace serene {

// Registers --task-file; `read` reads and checks the file when the flag is
// parsed, and its std::invalid_argument becomes the flag's one-line error
// (exit code 2, docs/cli.md "Errors").
void add_task_file_option(CLI::App& app, const std::string& what, std::function<void(const std::string& path)> read);

// The task file of a task whose file sets only its reward areas (the arm, Curling).
struct RewardAreaTaskFile {
  std::string path;  // as given; empty: no task file
  std::vector<RewardArea> areas;  // the task's own until a file is read
  double low, high;  // the box the centres must lie in: the task's BD bounds
};

void add_reward_area_task_file(CLI::App& app, RewardAreaTaskFile& file);
// config.json's "task_file" record, {"path", "task"}, when a file was given.
void describe_task_file(const RewardAreaTaskFile& file, nlohmann::json& task_settings);
void read_task_file_record(const nlohmann::json& task_settings, RewardAreaTaskFile& file);

}  // namespace serene
