#include "experiment/output/output_dir.hpp"

#include <fcntl.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/files/atomic_file.hpp"

namespace serene {

namespace fs = std::filesystem;

namespace {

constexpr const char* kConfigFile = "config.json";

std::string kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::not_found: return "nothing";
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "a special file";
  }
}

// "a FIFO", or "a symbolic link to a FIFO".
std::string what_is(const fs::path& path) {
  std::error_code error;
  const std::string target = kind_of(fs::status(path, error).type());
  return fs::is_symlink(fs::symlink_status(path, error)) ? "a symbolic link to " + target : target;
}

// A file a run writes under its own name (not a temporary of one).
bool is_run_output(const std::string& name) {
  const std::string csv = ".csv";
  return name == kConfigFile || name == "summary.json" || name == kCheckpointFileName ||
         (name.size() > csv.size() && name.compare(name.size() - csv.size(), csv.size(), csv) == 0);
}

// The run's writes rename a new regular file over each of its names, which
// would replace whatever else holds one (a FIFO, a device, a link).
void refuse_irregular_run_files(const std::string& dir) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (is_run_output(name) && !fs::is_regular_file(entry.symlink_status(error)))
      throw std::runtime_error("--out " + dir + " holds " + name + ", which is " + what_is(entry.path()) +
                               ", not a regular file a run could replace");
  }
}

// The writes are renames in `folder`: it must take a new file. Throws
// std::runtime_error(refusal) if it does not.
void require_writable_folder(const fs::path& folder, const std::string& refusal) {
  const std::string probe = (folder / ".serene-write-test").string();
  try {
    write_file_atomically(probe, "");
  } catch (const std::runtime_error&) {
    throw std::runtime_error(refusal);
  }
  std::error_code error;
  fs::remove(probe, error);
}

}  // namespace

bool is_run_file(const std::string& name) {
  return is_run_output(name) || is_run_output(temporary_target(name));
}

void prepare_output_dir(const std::string& path, bool overwrite) {
  std::error_code error;
  if (fs::exists(fs::symlink_status(path, error))) {
    if (!fs::is_directory(fs::status(path, error)))
      throw std::runtime_error("--out " + path + " is " + what_is(path) + ", not a folder");
    if (!fs::is_empty(path, error) && !overwrite)
      throw std::runtime_error("--out " + path + " is not empty (pass --overwrite to replace its results)");
    refuse_irregular_run_files(path);
  } else if (!fs::create_directories(path, error)) {
    throw std::runtime_error("cannot create --out folder " + path + ": " + error.message());
  }
  require_writable_folder(path, "--out folder " + path + " is not writable");
}

ExclusiveLock lock_run_folder(const std::string& path) {
  ExclusiveLock lock(path, O_RDONLY | O_DIRECTORY);
  if (lock.outcome() == ExclusiveLock::Outcome::held_elsewhere)
    throw std::runtime_error("--out " + path + " is in use by another run; wait for it to end, or stop it");
  return lock;
}

void remove_earlier_run(const std::string& dir) {
  const fs::path folder(dir);
  const auto remove = [](const fs::path& file) {
    std::error_code error;
    if (!fs::remove(file, error) && error)
      throw std::runtime_error("cannot remove the earlier run's " + file.string() + ": " + error.message());
  };
  // These two alone make a folder look resumable or finished: they go first,
  // from any folder, so that the new run never looks so by files it did not write.
  remove(folder / kCheckpointFileName);
  remove(folder / "summary.json");
  // A folder of the user's own may hold CSVs that no run wrote: the rest goes
  // only from a run folder.
  std::error_code error;
  if (!fs::is_regular_file(folder / kConfigFile, error)) return;
  std::vector<fs::path> earlier;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name != kConfigFile && is_run_file(name)) earlier.push_back(entry.path());
  }
  for (const fs::path& file : earlier) remove(file);
}

std::string check_output_file(const std::string& path, bool overwrite) {
  std::error_code error;
  std::string target = path;
  if (fs::exists(fs::symlink_status(path, error))) {
    if (!fs::is_regular_file(fs::status(path, error)))
      throw std::runtime_error("--out " + path + " is " + what_is(path) + ", not a regular file");
    if (!overwrite) throw std::runtime_error("--out " + path + " exists (pass --overwrite to replace it)");
    // Through a link, the file it names is replaced and the link stays.
    if (fs::is_symlink(fs::symlink_status(path, error))) target = fs::canonical(path).string();
  } else {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, error))
      throw std::runtime_error("--out " + path + ": folder " + parent.string() + " does not exist");
  }
  const fs::path folder = fs::path(target).parent_path();
  require_writable_folder(folder.empty() ? fs::path(".") : folder,
                          "--out " + path + ": folder " + (folder.empty() ? "." : folder.string()) + " is not writable");
  return target;
}

}  // namespace serene
