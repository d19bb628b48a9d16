#include "engine/asset_path.hpp"

#include <filesystem>
#include <system_error>

namespace serene {

std::string find_asset(const std::string& name, const std::string& source_tree_path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);  // Linux: the running binary
  if (!error) {
    const fs::path installed = executable.parent_path() / SERENE_ASSETS_FROM_BIN / name;
    if (fs::is_regular_file(installed, error)) return installed.lexically_normal().string();
  }
  return source_tree_path;
}

}  // namespace serene
