#pragma once
// A setting with a few named values: the flag takes one of the names and
// config.json stores the name, so both read the same words.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace serene {

template <typename Enum>
using NamedValues = std::vector<std::pair<std::string, Enum>>;

template <typename Enum>
const std::string& name_of(const NamedValues<Enum>& names, Enum value) {
  for (const auto& [name, named] : names)
    if (named == value) return name;
  throw std::logic_error("a setting's value has no name");
}

// Throws std::invalid_argument for a name not in the list (a config.json
// edited by hand).
template <typename Enum>
Enum value_named(const NamedValues<Enum>& names, const std::string& name, const std::string& setting) {
  for (const auto& [known, value] : names)
    if (known == name) return value;
  throw std::invalid_argument(setting + ": unknown value '" + name + "'");
}

// --flag NAME, one of `names`, written into `value`; its default is shown by name.
template <typename Enum>
CLI::Option* add_named_option(CLI::App& app, const std::string& flag, Enum& value, const NamedValues<Enum>& names,
                              const std::string& help) {
  std::vector<std::string> choices;
  for (const auto& entry : names) choices.push_back(entry.first);
  return app
      .add_option_function<std::string>(
          flag, [&value, names, flag](const std::string& name) { value = value_named(names, name, flag); }, help)
      ->check(CLI::IsMember(choices))
      ->default_str(name_of(names, value));
}

}  // namespace serene
