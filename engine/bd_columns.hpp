#pragma once
// Names of the BD columns in output files: bd_x, bd_y for a 2-D BD (the paper
// tasks' files, docs/cli.md), bd0 .. bd{d-1} for any other dimension.
#include <cstddef>
#include <string>
#include <vector>

namespace serene {

// Each name with `prefix` before it, e.g. "ancestor_bd_x".
std::vector<std::string> bd_column_names(std::size_t bd_dims, const std::string& prefix = "");

}  // namespace serene
