#pragma once
// One setting of a plug-in (a task or an algorithm), written once: its flag,
// its place in config.json, its type and range or choices, its default, its
// help and the paper's symbol. The command line, config.json's write and read
// (and so the resume comparison), the Python keywords and docs/cli.md's tables
// are all made from these entries (settings_schema.hpp); setting_kinds.hpp
// makes them.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace serene {

enum class SettingKind { whole, real, choice, text };

// The words a plug-in writes for one of its settings.
struct SettingWords {
  std::string flag;     // "--chunk-size"; the Python keyword is chunk_size
  std::string section;  // config.json: the object of the plug-in's part that holds it ("": the part itself)
  std::string key;      // config.json: its key there
  std::string help;     // for --help, docs/cli.md and the Python docstrings
  std::string symbol;   // the paper's, if it has one
};

// A setting as the command line, Python and the docs describe it.
struct SettingInfo {
  SettingWords words;
  SettingKind kind = SettingKind::whole;
  std::string range;                 // whole: "1..256" or ">= 3"; real: "> 0"
  std::vector<std::string> choices;  // choice
  std::string default_text;          // as docs/cli.md and Python show it
  // false: config.json holds it only when it is not the default, so that the
  // files of a run that leaves it are those of the builds before it.
  bool recorded_when_default = true;
  // A record without it (a run folder of a build before it) means the default.
  bool absent_means_default = false;

  std::string keyword() const {
    std::string keyword = words.flag.substr(2);
    std::replace(keyword.begin(), keyword.end(), '-', '_');
    return keyword;
  }
};

inline const char* kind_name(SettingKind kind) {
  switch (kind) {
    case SettingKind::whole: return "whole number";
    case SettingKind::real: return "number";
    case SettingKind::choice: return "name";
    case SettingKind::text: return "path";
  }
  return "";
}

// A setting whose value lives in a `Root` (a run's PluginSettings, or the
// AlgorithmSettings every algorithm shares).
template <typename Root>
struct Setting {
  SettingInfo info;
  // Registers its flag, bound to its value in `root` (which must outlive `app`).
  std::function<void(CLI::App& app, Root& root)> add_option;
  // Its value as config.json records it; null: nothing to record.
  std::function<nlohmann::json(const Root& root)> value;
  // Takes back a recorded value; throws nlohmann::json::exception or std::invalid_argument.
  std::function<void(const nlohmann::json& value, Root& root)> read;
  // Throws std::invalid_argument naming the flag for a value out of range.
  std::function<void(const Root& root)> check = [](const Root&) {};
};

template <typename Root>
using SettingsSchema = std::vector<Setting<Root>>;

}  // namespace serene
