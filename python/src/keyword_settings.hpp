#pragma once
// Keyword settings of the Python module, checked against their entries
// (algorithms/bindings/setting.hpp) and read as the command line's flags, so
// that they keep the flags' defaults and checks: the keyword pop_size is the
// flag --pop-size.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/bindings/setting.hpp"

namespace serene {

// What a Python value is, as far as a setting's type goes.
enum class GivenType { whole, real, text, other };

struct GivenSetting {
  std::string keyword;
  GivenType type = GivenType::other;
  std::string text;         // the value as a flag's text
  std::string description;  // "float 32.5", for the error line
};

// A value of a type its setting does not take: Python's TypeError.
struct SettingTypeError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Parses `given` over the flags of `accepted`, registered on `app`. Throws
// SettingTypeError for a value of a type its setting does not take, and
// std::invalid_argument for a keyword not in `accepted` or a value its flag
// refuses; each one line naming `owner` and the keyword.
void parse_keyword_settings(CLI::App& app, const std::vector<SettingInfo>& accepted,
                            const std::vector<GivenSetting>& given, const std::string& owner);

}  // namespace serene
