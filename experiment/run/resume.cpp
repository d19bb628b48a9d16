#include "experiment/run/resume.hpp"

#include <filesystem>
#include <fstream>

#include "cli/command_line.hpp"
#include "experiment/run/settings_differences.hpp"
#include "experiment/run/usage_error.hpp"

namespace serene {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// The checkpoint's settings, as JSON.
json stored_settings(const Checkpoint& checkpoint, const std::string& dir) {
  try {
    return json::parse(checkpoint.settings);
  } catch (const json::exception&) {
    throw UsageError(dir + "/" + kCheckpointFileName + " is corrupt (its settings are not JSON)");
  }
}

}  // namespace

void check_same_settings(const Checkpoint& checkpoint, const json& config, const std::string& dir) {
  const std::string differences =
      settings_differences(stored_settings(checkpoint, dir), result_settings(config), "checkpoint", "now");
  if (!differences.empty()) throw UsageError("--resume " + dir + ": settings differ from the checkpoint's: " + differences);
}

bool config_file_agrees(const Checkpoint& checkpoint, const std::string& dir) {
  std::ifstream in(fs::path(dir) / "config.json");
  const json file = in ? json::parse(in, nullptr, false) : json();
  if (!file.is_object()) return false;
  const std::string differences =
      settings_differences(stored_settings(checkpoint, dir), result_settings(file), "checkpoint", "config.json");
  if (!differences.empty())
    throw UsageError("--resume " + dir + ": config.json disagrees with the checkpoint: " + differences);
  return true;
}

Checkpoint prepare_resume(CLI::App& app, RunConfig& config, const TaskBinding& task,
                          const std::vector<std::string>& command_line) {
  const std::string dir = config.resume;
  if (config.overwrite) throw UsageError("--resume continues the run in " + dir + "; it cannot take --overwrite");
  if (!config.eval.empty()) throw UsageError("--resume continues a run; it cannot take --eval");
  std::error_code error;
  if (!config.out.empty() && !fs::equivalent(config.out, dir, error))
    throw UsageError("--resume continues the run in " + dir + "; --out " + config.out + " names another folder");
  const std::string path = (fs::path(dir) / kCheckpointFileName).string();
  if (!fs::exists(path, error)) throw UsageError(dir + " holds no checkpoint (no " + path + ")");
  Checkpoint checkpoint;
  try {
    checkpoint = read_checkpoint(path, task.bd_dims);
  } catch (const CheckpointError& bad) {
    throw UsageError(bad.what());
  }
  if (checkpoint.task != task.name)
    throw UsageError(dir + " holds a checkpoint of task " + checkpoint.task + "; this is serene_" + task.name);
  if (app.count("--algo") && config.algorithm != checkpoint.algorithm)
    throw UsageError(dir + " holds a checkpoint of algorithm " + checkpoint.algorithm + "; --algo " +
                     config.algorithm + " was given");

  const json settings = stored_settings(checkpoint, dir);
  try {
    check_record_fields(settings, task);
  } catch (const std::invalid_argument& bad) {
    throw UsageError(path + " is corrupt: its settings: " + bad.what());
  }
  // The header names the run as its settings do (the settings are what runs).
  const auto check_header = [&](const char* field, const std::string& header) {
    if (settings.at(field) != header)
      throw UsageError(path + " is corrupt: its header says " + field + " " + header + ", its settings " +
                       settings.at(field).dump());
  };
  check_header("task", checkpoint.task);
  check_header("algorithm", checkpoint.algorithm);
  try {
    read_result_settings(settings, task, config);
  } catch (const json::exception& bad) {
    throw UsageError(path + ": its settings do not fit this build: " + bad.what());
  } catch (const std::invalid_argument& bad) {
    throw UsageError(path + ": its settings do not fit this build: " + bad.what());
  }
  parse_arguments(app, {command_line.begin() + 1, command_line.end()});  // parsed once already: it cannot fail now
  config.out = dir;
  return checkpoint;
}

}  // namespace serene
