#include "experiment/run/settings_differences.hpp"

namespace serene {

std::string settings_differences(const nlohmann::json& first, const nlohmann::json& second, const std::string& first_name,
                                 const std::string& second_name) {
  const nlohmann::json first_leaves = first.flatten(), second_leaves = second.flatten();
  std::string differences;
  const auto add = [&](const std::string& pointer, const nlohmann::json& from, const nlohmann::json& to) {
    differences += (differences.empty() ? "" : "; ") + pointer.substr(1) + " (" + first_name + ": " +
                   (from.is_null() ? "unset" : from.dump()) + ", " + second_name + ": " +
                   (to.is_null() ? "unset" : to.dump()) + ")";
  };
  for (const auto& [pointer, value] : first_leaves.items())
    if (!second_leaves.contains(pointer) || second_leaves[pointer] != value)
      add(pointer, value, second_leaves.contains(pointer) ? second_leaves[pointer] : nlohmann::json());
  for (const auto& [pointer, value] : second_leaves.items())
    if (!first_leaves.contains(pointer)) add(pointer, nlohmann::json(), value);
  return differences;
}

}  // namespace serene
