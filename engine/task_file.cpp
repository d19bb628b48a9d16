#include "engine/task_file.hpp"

#include <filesystem>
#include <fstream>

namespace serene {

nlohmann::json read_task_file_json(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument("task file " + path + ": cannot read it");
  // Read up to the bound and a byte more: a device such as /dev/zero never ends.
  std::string text(kMaxTaskFileBytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) throw std::invalid_argument("task file " + path + ": cannot read it");
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > kMaxTaskFileBytes)
    throw std::invalid_argument("task file " + path + ": longer than " + std::to_string(kMaxTaskFileBytes) + " bytes");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {  // a syntax error, or a number too big for a double
    throw std::invalid_argument("task file " + path + ": not JSON: " + error.what());
  }
}

std::string task_file_folder(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

}  // namespace serene
