#pragma once
// How two records of a run's settings differ, leaf by leaf, for the line that
// refuses to mix them (a checkpoint and the command line, a checkpoint and
// config.json, campaign.json and the command).
#include <nlohmann/json.hpp>
#include <string>

namespace serene {

// "budget (checkpoint: 1000, now: 2000); ..." for every leaf that differs,
// `first` and `second` naming the two sides; "" if none does.
std::string settings_differences(const nlohmann::json& first, const nlohmann::json& second, const std::string& first_name,
                                 const std::string& second_name);

}  // namespace serene
