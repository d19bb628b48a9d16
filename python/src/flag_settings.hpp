#pragma once
// Keyword settings of the Python module read as the command line's flags, so
// that a task's or an algorithm's settings keep the defaults and checks of its
// binding: the keyword pop_size is the flag --pop-size.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace serene {

// A keyword and its value as a flag's text.
using FlagSetting = std::pair<std::string, std::string>;

// The long flag names (--pop-size) that `add` registers on an app.
std::vector<std::string> flags_registered_by(const std::function<void(CLI::App& app)>& add);

// Parses `settings` over the options registered on `app`. Throws
// std::invalid_argument naming a keyword that is not one of `accepted` flags
// (and the keywords `owner` takes) or a value its flag refuses.
void parse_flag_settings(CLI::App& app, const std::vector<std::string>& accepted,
                         const std::vector<FlagSetting>& settings, const std::string& owner);

}  // namespace serene
