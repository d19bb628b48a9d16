#include "apps/campaign/run_folder.hpp"

#include <filesystem>

namespace serene {

namespace fs = std::filesystem;

RunFolderState run_folder_state(const std::string& folder) {
  std::error_code error;
  if (!fs::exists(folder, error) || fs::is_empty(folder, error)) return RunFolderState::absent;
  if (fs::exists(fs::path(folder) / "summary.json", error)) return RunFolderState::complete;
  if (fs::exists(fs::path(folder) / "checkpoint.bin", error)) return RunFolderState::resumable;
  return RunFolderState::partial;
}

void remove_leftover_temporaries(const std::string& folder) {
  std::error_code error;
  if (!fs::is_directory(folder, error)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, error))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(entry.path(), error);
}

}  // namespace serene
