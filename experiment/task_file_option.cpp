#include "experiment/task_file_option.hpp"

#include "engine/reward_area_fields.hpp"
#include "engine/task_file.hpp"

namespace serene {

void add_task_file_option(CLI::App& app, const std::string& what, std::function<void(const std::string& path)> read) {
  app.add_option_function<std::string>(
         "--task-file",
         [read = std::move(read)](const std::string& path) {
           try {
             read(path);
           } catch (const std::invalid_argument& error) {
             throw CLI::ValidationError(error.what());  // the message names the file and the field
           }
         },
         what + " from a JSON file (docs/task_files.md)")
      ->type_name("FILE.json");
}

void add_reward_area_task_file(CLI::App& app, RewardAreaTaskFile& file) {
  add_task_file_option(app, "The reward areas", [&file](const std::string& path) {
    file.areas = read_task_file(path, [&file](const nlohmann::json& document, const std::string&) {
      return reward_area_task_from_json(document, file.low, file.high);
    });
    file.path = path;
  });
}

void describe_task_file(const RewardAreaTaskFile& file, nlohmann::json& task_settings) {
  if (file.path.empty()) return;
  task_settings["task_file"] = {{"path", file.path}, {"task", {{"reward_areas", reward_areas_to_json(file.areas)}}}};
}

void read_task_file_record(const nlohmann::json& task_settings, RewardAreaTaskFile& file) {
  if (!task_settings.contains("task_file")) return;
  const nlohmann::json& record = task_settings.at("task_file");
  record.at("path").get_to(file.path);
  file.areas = reward_area_task_from_json(record.at("task"), file.low, file.high);
}

}  // namespace serene
