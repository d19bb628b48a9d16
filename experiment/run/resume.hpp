#pragma once
// --resume DIR: a run folder read back and checked before a run continues
// from its checkpoint (docs/cli.md, "Checkpoints"). Every refusal is a
// UsageError (usage_error.hpp), thrown before anything is touched.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/task/task_binding.hpp"

namespace serene {

// Refuses to resume a run whose settings (flags given now, or this build's
// defaults) differ from those the checkpoint was written with.
void check_same_settings(const Checkpoint& checkpoint, const nlohmann::json& config, const std::string& dir);

// Whether DIR/config.json can stay as it is. One that is readable (a JSON
// object) must record the checkpoint's run: if not, the folder mixes two runs
// and the resume is refused. A missing or unreadable one is written again
// from the checkpoint (false).
bool config_file_agrees(const Checkpoint& checkpoint, const std::string& dir);

// --resume DIR: reads DIR's checkpoint, takes the run's settings from it and
// parses the command line over them again, so that the flags given now win:
// --threads may change, and any other flag given must agree with the run's
// (run_session() compares the settings). Refuses, before touching anything,
// whatever cannot continue it.
Checkpoint prepare_resume(CLI::App& app, RunConfig& config, const TaskBinding& task,
                          const std::vector<std::string>& command_line);

}  // namespace serene
