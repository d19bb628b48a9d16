#include "engine/bd_columns.hpp"

namespace serene {

std::vector<std::string> bd_column_names(std::size_t bd_dims, const std::string& prefix) {
  if (bd_dims == 2) return {prefix + "bd_x", prefix + "bd_y"};
  std::vector<std::string> names;
  for (std::size_t d = 0; d < bd_dims; ++d) names.push_back(prefix + "bd" + std::to_string(d));
  return names;
}

}  // namespace serene
