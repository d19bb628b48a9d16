#include "cli/command_line.hpp"

#include <algorithm>

namespace serene {

void parse_arguments(CLI::App& app, std::vector<std::string> arguments) {
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
  try {
    app.parse(arguments);
  } catch (const CLI::ExtrasError&) {
    // remaining() is in the order given; the error lists its argument last first.
    std::vector<std::string> extras = app.remaining();
    std::reverse(extras.begin(), extras.end());
    throw CLI::ExtrasError(extras);
  }
}

}  // namespace serene
