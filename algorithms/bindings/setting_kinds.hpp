#pragma once
// The kinds of setting a plug-in declares (setting.hpp): a whole number in a
// range, a positive real, one of a few names, a path. Each is bound to where
// its value lives (a Place) and takes its default from there.
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "algorithms/bindings/setting.hpp"
#include "cli/named_option.hpp"
#include "cli/whole_number.hpp"
#include "engine/plugin_settings.hpp"

namespace serene {

// Where a setting's value lives in a Root.
template <typename Root, typename T>
struct Place {
  std::function<T&(Root& root)> get;
  std::function<T(const Root& root)> value;
};

// A member of a plug-in's own settings struct, held in a run's PluginSettings.
template <typename Settings, typename T>
Place<PluginSettings, T> in_plugin(T Settings::*member) {
  return {[member](PluginSettings& own) -> T& { return own.get<Settings>().*member; },
          [member](const PluginSettings& own) { return own.value<Settings>().*member; }};
}

// A member of the Root itself.
template <typename Root, typename T>
Place<Root, T> member_of(T Root::*member) {
  return {[member](Root& root) -> T& { return root.*member; }, [member](const Root& root) { return root.*member; }};
}

namespace setting_detail {

// The parts every kind shares: the value recorded as it is, read back as it was.
template <typename Root, typename T>
Setting<Root> stored_as_is(SettingWords words, SettingKind kind, const Place<Root, T>& place) {
  Setting<Root> setting;
  setting.info.words = std::move(words);
  setting.info.kind = kind;
  setting.value = [place](const Root& root) { return nlohmann::json(place.value(root)); };
  setting.read = [place](const nlohmann::json& value, Root& root) { value.get_to(place.get(root)); };
  return setting;
}

}  // namespace setting_detail

template <typename Root, typename T>
Setting<Root> whole_setting(SettingWords words, const Place<Root, T>& place, T min,
                            T max = std::numeric_limits<T>::max()) {
  Setting<Root> setting = setting_detail::stored_as_is(std::move(words), SettingKind::whole, place);
  const bool unbounded = max == std::numeric_limits<T>::max();
  setting.info.range = unbounded ? ">= " + std::to_string(min) : std::to_string(min) + ".." + std::to_string(max);
  setting.info.default_text = std::to_string(place.value(Root{}));
  const std::string flag = setting.info.words.flag, help = setting.info.words.help;
  setting.add_option = [place, min, max, flag, help](CLI::App& app, Root& root) {
    app.add_option(flag, place.get(root), help)->transform(whole_number_in<T>(min, max))->capture_default_str();
  };
  setting.check = [place, min, max, flag, unbounded](const Root& root) {
    const T value = place.value(root);
    if (value < min || value > max)
      throw std::invalid_argument(flag + " must be " +
                                  (unbounded ? "at least " + std::to_string(min)
                                             : "in " + std::to_string(min) + ".." + std::to_string(max)) +
                                  " (got " + std::to_string(value) + ")");
  };
  return setting;
}

template <typename Root>
Setting<Root> positive_real_setting(SettingWords words, const Place<Root, double>& place) {
  Setting<Root> setting = setting_detail::stored_as_is(std::move(words), SettingKind::real, place);
  setting.info.range = "> 0";
  setting.info.default_text = nlohmann::json(place.value(Root{})).dump();
  const std::string flag = setting.info.words.flag, help = setting.info.words.help;
  setting.add_option = [place, flag, help](CLI::App& app, Root& root) {
    app.add_option(flag, place.get(root), help)->capture_default_str();
  };
  setting.check = [place, flag](const Root& root) {
    const double value = place.value(root);
    if (!(value > 0) || !std::isfinite(value)) throw std::invalid_argument(flag + " must be a positive number");
  };
  return setting;
}

// A setting with a few named values: flags, config.json and Python take the names.
template <typename Root, typename T>
Setting<Root> choice_setting(SettingWords words, const Place<Root, T>& place, const NamedValues<T>& names) {
  Setting<Root> setting;
  setting.info.words = std::move(words);
  setting.info.kind = SettingKind::choice;
  for (const auto& entry : names) setting.info.choices.push_back(entry.first);
  setting.info.default_text = name_of(names, place.value(Root{}));
  const std::string flag = setting.info.words.flag, help = setting.info.words.help,
                    key = setting.info.words.key;
  setting.add_option = [place, names, flag, help](CLI::App& app, Root& root) {
    add_named_option(app, flag, place.get(root), names, help);
  };
  setting.value = [place, names](const Root& root) { return nlohmann::json(name_of(names, place.value(root))); };
  setting.read = [place, names, key](const nlohmann::json& value, Root& root) {
    place.get(root) = value_named(names, value.get<std::string>(), key);
  };
  return setting;
}

// A file's path; `default_text` says what the default is (not the build's own path).
template <typename Root>
Setting<Root> path_setting(SettingWords words, const Place<Root, std::string>& place, std::string default_text) {
  Setting<Root> setting = setting_detail::stored_as_is(std::move(words), SettingKind::text, place);
  setting.info.default_text = std::move(default_text);
  const std::string flag = setting.info.words.flag, help = setting.info.words.help;
  setting.add_option = [place, flag, help](CLI::App& app, Root& root) {
    app.add_option(flag, place.get(root), help)->capture_default_str();
  };
  return setting;
}

// Not the paper's, added later: config.json records it only when it is not the
// default, so that the files of a run without it stay those of the builds before it.
template <typename Root>
Setting<Root> recorded_only_when_set(Setting<Root> setting) {
  setting.info.recorded_when_default = false;
  return setting;
}

// Recorded always, but missing from the run folders of builds before it: their runs had the default.
template <typename Root>
Setting<Root> absent_in_older_runs(Setting<Root> setting) {
  setting.info.absent_means_default = true;
  return setting;
}

}  // namespace serene
