#pragma once
// Parsing a command line with CLI11, in the order it was typed.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace serene {

// Parses `arguments` (the program's name left out) on `app`. CLI11 takes a
// vector last first, and its ExtrasError reverses what it lists; here the
// unexpected arguments are named in the order given. Throws CLI::ParseError.
void parse_arguments(CLI::App& app, std::vector<std::string> arguments);

}  // namespace serene
