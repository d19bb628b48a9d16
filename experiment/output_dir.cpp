#include "experiment/output_dir.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "experiment/atomic_file.hpp"

namespace serene {

namespace fs = std::filesystem;

void prepare_output_dir(const std::string& path, bool overwrite) {
  std::error_code error;
  if (fs::exists(path, error)) {
    if (!fs::is_directory(path, error)) throw std::runtime_error("--out " + path + " exists and is not a folder");
    if (!fs::is_empty(path, error) && !overwrite)
      throw std::runtime_error("--out " + path + " is not empty (pass --overwrite to replace its results)");
  } else if (!fs::create_directories(path, error)) {
    throw std::runtime_error("cannot create --out folder " + path + ": " + error.message());
  }
  const std::string probe = (fs::path(path) / ".serene-write-test").string();
  try {
    write_file_atomically(probe, "");
  } catch (const std::runtime_error&) {
    throw std::runtime_error("--out folder " + path + " is not writable");
  }
  fs::remove(probe, error);
}

void check_output_file(const std::string& path, bool overwrite) {
  std::error_code error;
  if (fs::exists(path, error)) {
    if (fs::is_directory(path, error)) throw std::runtime_error("--out " + path + " is a folder, expected a file");
    if (!overwrite) throw std::runtime_error("--out " + path + " exists (pass --overwrite to replace it)");
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, error))
    throw std::runtime_error("--out " + path + ": folder " + parent.string() + " does not exist");
}

}  // namespace serene
