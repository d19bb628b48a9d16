#include "python/src/keyword_settings.hpp"

#include "cli/command_line.hpp"

namespace serene {

namespace {

bool takes(SettingKind kind, GivenType type) {
  switch (kind) {
    case SettingKind::whole: return type == GivenType::whole;
    case SettingKind::real: return type == GivenType::whole || type == GivenType::real;
    case SettingKind::choice:
    case SettingKind::text: return type == GivenType::text;
  }
  return false;
}

std::string expected(const SettingInfo& info) {
  std::string text = std::string("a ") + kind_name(info.kind);
  if (info.kind == SettingKind::choice) {
    std::string names;
    for (const std::string& choice : info.choices) names += (names.empty() ? "" : ", ") + choice;
    text += " (" + names + ")";
  }
  return text;
}

}  // namespace

void parse_keyword_settings(CLI::App& app, const std::vector<SettingInfo>& accepted,
                            const std::vector<GivenSetting>& given, const std::string& owner) {
  std::vector<std::string> arguments;
  for (const GivenSetting& setting : given) {
    const SettingInfo* info = nullptr;
    for (const SettingInfo& candidate : accepted)
      if (candidate.keyword() == setting.keyword) info = &candidate;
    if (info == nullptr) {
      std::string known;
      for (const SettingInfo& candidate : accepted) known += (known.empty() ? "" : ", ") + candidate.keyword();
      throw std::invalid_argument("unknown setting '" + setting.keyword + "' for " + owner +
                                  " (it takes: " + (known.empty() ? "none" : known) + ")");
    }
    if (!takes(info->kind, setting.type))
      throw SettingTypeError(owner + ": " + setting.keyword + " must be " + expected(*info) + " (got " +
                             setting.description + ")");
    arguments.push_back(info->words.flag + "=" + setting.text);  // one token: values may start with '-'
  }
  try {
    parse_arguments(app, arguments);
  } catch (const CLI::ParseError& error) {
    throw std::invalid_argument(owner + ": " + error.what());
  }
}

}  // namespace serene
