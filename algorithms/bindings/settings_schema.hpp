#pragma once
// What the harness does with a plug-in's settings (setting.hpp), entry by
// entry: their flags, their checks, their part of config.json and its
// reading back.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/bindings/setting.hpp"

namespace serene {

// Registers the flags of `schema` bound to `root`; a flag `app` already has
// (a setting two algorithms read, ME's --me-initial) is registered once.
template <typename Root>
void add_setting_options(CLI::App& app, const SettingsSchema<Root>& schema, Root& root) {
  for (const Setting<Root>& setting : schema)
    if (app.get_option_no_throw(setting.info.words.flag) == nullptr) setting.add_option(app, root);
}

template <typename Root>
void check_settings(const SettingsSchema<Root>& schema, const Root& root) {
  for (const Setting<Root>& setting : schema) setting.check(root);
}

// The object of `part` that holds a setting: its section, or `part` itself.
inline nlohmann::json& section_of(nlohmann::json& part, const SettingInfo& info) {
  return info.words.section.empty() ? part : part[info.words.section];
}
inline const nlohmann::json& section_of(const nlohmann::json& part, const SettingInfo& info) {
  return info.words.section.empty() ? part : part.at(info.words.section);
}

// Adds the settings to `part`, config.json's "algorithm_settings" or "task_settings".
template <typename Root>
void write_settings(const SettingsSchema<Root>& schema, const Root& root, nlohmann::json& part) {
  for (const Setting<Root>& setting : schema) {
    const nlohmann::json value = setting.value(root);
    if (value.is_null() || (!setting.info.recorded_when_default && value == setting.value(Root{}))) continue;
    section_of(part, setting.info)[setting.info.words.key] = value;
  }
}

// Sets every setting of `schema` in `root` (in place: flags stay bound) to its
// value in `part`; one left out of the record is its default if the record may
// leave it out, otherwise nlohmann::json::exception.
template <typename Root>
void read_settings(const SettingsSchema<Root>& schema, const nlohmann::json& part, Root& root) {
  for (const Setting<Root>& setting : schema) {
    const SettingInfo& info = setting.info;
    const bool optional = !info.recorded_when_default || info.absent_means_default;
    const nlohmann::json* section = info.words.section.empty() || part.contains(info.words.section) || !optional
                                        ? &section_of(part, info)
                                        : nullptr;
    if (section != nullptr && (!optional || section->contains(info.words.key)))
      setting.read(section->at(info.words.key), root);
    else
      setting.read(setting.value(Root{}), root);
  }
}

template <typename Root>
std::vector<SettingInfo> infos_of(const SettingsSchema<Root>& schema) {
  std::vector<SettingInfo> infos;
  for (const Setting<Root>& setting : schema) infos.push_back(setting.info);
  return infos;
}

}  // namespace serene
