#pragma once
// A task file (docs/task_files.md): a JSON document a user wrote. Every error
// reading or checking one is a single std::invalid_argument line
// "task file PATH: FIELD: problem".
#include <cstddef>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "engine/json_fields.hpp"

namespace serene {

// A task file's bound: its largest scenes (16 lasers, 64 areas) take a few KB.
inline constexpr std::size_t kMaxTaskFileBytes = 1 << 20;

// The document in `path`; refuses an unreadable file, one longer than the
// bound and one that is not JSON.
nlohmann::json read_task_file_json(const std::string& path);
// The folder relative paths in the file are taken from.
std::string task_file_folder(const std::string& path);

// read(document, folder) on task file `path`, its JsonFieldError named after the file.
template <class Read>
auto read_task_file(const std::string& path, Read&& read) {
  const nlohmann::json document = read_task_file_json(path);
  try {
    return read(document, task_file_folder(path));
  } catch (const JsonFieldError& error) {
    throw std::invalid_argument("task file " + path + ": " + error.what());
  }
}

}  // namespace serene
