#include "experiment/task/task_file_option.hpp"

#include "engine/reward_area_fields.hpp"
#include "engine/task_file.hpp"

namespace serene {

Setting<PluginSettings> task_file_setting(const std::string& what,
                                          std::function<void(const std::string& path, PluginSettings& own)> load,
                                          std::function<nlohmann::json(const PluginSettings& own)> record,
                                          std::function<void(const nlohmann::json& record, PluginSettings& own)> read) {
  Setting<PluginSettings> setting;
  setting.info.words = {"--task-file", "", "task_file", what + " from a JSON file (docs/task_files.md)", ""};
  setting.info.kind = SettingKind::text;
  setting.info.default_text = "the task's own";
  setting.info.recorded_when_default = false;  // the record of a file given; without one, none
  const std::string help = setting.info.words.help;
  setting.add_option = [load = std::move(load), help](CLI::App& app, PluginSettings& own) {
    app.add_option_function<std::string>(
           "--task-file",
           [load, &own](const std::string& path) {
             try {
               load(path, own);
             } catch (const std::invalid_argument& error) {
               throw CLI::ValidationError(error.what());  // the message names the file and the field
             }
           },
           help)
        ->type_name("FILE.json");
  };
  setting.value = std::move(record);
  setting.read = std::move(read);
  return setting;
}

Setting<PluginSettings> reward_area_task_file_setting(const Place<PluginSettings, RewardAreaTaskFile>& place) {
  return task_file_setting(
      "The reward areas",
      [place](const std::string& path, PluginSettings& own) {
        RewardAreaTaskFile& file = place.get(own);
        file.areas = read_task_file(path, [&file](const nlohmann::json& document, const std::string&) {
          return reward_area_task_from_json(document, file.low, file.high);
        });
        file.path = path;
      },
      [place](const PluginSettings& own) {
        const RewardAreaTaskFile file = place.value(own);
        if (file.path.empty()) return nlohmann::json();
        return nlohmann::json{{"path", file.path}, {"task", {{"reward_areas", reward_areas_to_json(file.areas)}}}};
      },
      [place](const nlohmann::json& record, PluginSettings& own) {
        RewardAreaTaskFile& file = place.get(own);
        file = place.value(PluginSettings{});
        if (record.is_null()) return;
        record.at("path").get_to(file.path);
        file.areas = reward_area_task_from_json(record.at("task"), file.low, file.high);
      });
}

}  // namespace serene
