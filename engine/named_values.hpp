#pragma once
// A setting with a few named values (a physics backend, a reward rule): the
// names are what flags take and config.json stores, one table per setting.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace serene {

template <typename Value>
using NamedValues = std::vector<std::pair<std::string, Value>>;

template <typename Value>
const std::string& name_of(const NamedValues<Value>& names, Value value) {
  for (const auto& [name, named] : names)
    if (named == value) return name;
  throw std::logic_error("a setting's value has no name");
}

// Throws std::invalid_argument naming `setting` and the known names.
template <typename Value>
Value value_named(const NamedValues<Value>& names, const std::string& name, const std::string& setting) {
  std::string known;
  for (const auto& [candidate, value] : names) {
    if (candidate == name) return value;
    known += (known.empty() ? "" : ", ") + candidate;
  }
  throw std::invalid_argument("unknown " + setting + " '" + name + "' (expected " + known + ")");
}

}  // namespace serene
