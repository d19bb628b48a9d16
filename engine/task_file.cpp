#include "engine/task_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace serene {

nlohmann::json read_task_file_json(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument("task file " + path + ": cannot read it");
  std::ostringstream text;
  text << file.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& error) {  // a syntax error, or a number too big for a double
    throw std::invalid_argument("task file " + path + ": not JSON: " + error.what());
  }
}

std::string task_file_folder(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

}  // namespace serene
