#pragma once
// Every file under a folder, with its content and modification time, to
// compare two runs or a folder before and after a command.
#include <filesystem>
#include <map>
#include <string>

#include "support/task_binary_test.hpp"

namespace serene::testing {

struct FileState {
  std::string content;
  std::filesystem::file_time_type modified;
};

// Files under `root` by relative path; only those ending in `suffix` if given.
inline std::map<std::string, FileState> folder_snapshot(const std::filesystem::path& root,
                                                        const std::string& suffix = "") {
  std::map<std::string, FileState> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = std::filesystem::relative(entry.path(), root).string();
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    files[name] = {slurp(entry.path()), entry.last_write_time()};
  }
  return files;
}

// The contents alone, for comparing folders written at different times.
inline std::map<std::string, std::string> folder_contents(const std::filesystem::path& root,
                                                          const std::string& suffix = "") {
  std::map<std::string, std::string> contents;
  for (const auto& [name, state] : folder_snapshot(root, suffix)) contents[name] = state.content;
  return contents;
}

}  // namespace serene::testing
