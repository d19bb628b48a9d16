#include "python/src/flag_settings.hpp"

#include <algorithm>
#include <stdexcept>

#include "experiment/command_line.hpp"

namespace serene {

namespace {

std::string keyword_of(const std::string& long_name) {
  std::string keyword = long_name;
  std::replace(keyword.begin(), keyword.end(), '-', '_');
  return keyword;
}

std::string flag_of(const std::string& keyword) {
  std::string flag = keyword;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return "--" + flag;
}

}  // namespace

std::vector<std::string> flags_registered_by(const std::function<void(CLI::App& app)>& add) {
  CLI::App app;
  app.set_help_flag();
  add(app);
  std::vector<std::string> flags;
  for (const CLI::Option* option : app.get_options())
    for (const std::string& name : option->get_lnames()) flags.push_back("--" + name);
  return flags;
}

void parse_flag_settings(CLI::App& app, const std::vector<std::string>& accepted,
                         const std::vector<FlagSetting>& settings, const std::string& owner) {
  std::vector<std::string> arguments;
  for (const auto& [keyword, value] : settings) {
    const std::string flag = flag_of(keyword);
    if (keyword.find('-') != std::string::npos || std::find(accepted.begin(), accepted.end(), flag) == accepted.end()) {
      std::string known;
      for (const std::string& name : accepted) known += (known.empty() ? "" : ", ") + keyword_of(name.substr(2));
      throw std::invalid_argument("unknown setting '" + keyword + "' for " + owner +
                                  " (it takes: " + (known.empty() ? "none" : known) + ")");
    }
    arguments.push_back(flag + "=" + value);  // one token: values may start with '-'
  }
  try {
    parse_arguments(app, arguments);
  } catch (const CLI::ParseError& error) {
    throw std::invalid_argument(owner + ": " + error.what());
  }
}

}  // namespace serene
