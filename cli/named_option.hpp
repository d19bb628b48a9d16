#pragma once
// A flag that takes one of a setting's names (engine/named_values.hpp).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/named_values.hpp"

namespace serene {

// --flag NAME, one of `names`, written into `value`; its default is shown by name.
template <typename Value>
CLI::Option* add_named_option(CLI::App& app, const std::string& flag, Value& value, const NamedValues<Value>& names,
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
