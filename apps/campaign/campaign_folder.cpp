#include "apps/campaign/campaign_folder.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiment/files/atomic_file.hpp"

namespace serene {

namespace fs = std::filesystem;

std::string run_folder_path(const std::string& out, const RunSpec& run) {
  return (fs::path(out) / run.task / run.algorithm / ("seed_" + std::to_string(run.seed))).string();
}

namespace {

// Whether `dir` holds anything but its lock file.
bool holds_other_files(const fs::path& dir) {
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
    if (entry.path().filename() != kCampaignLockName) return true;
  return false;
}

}  // namespace

OpenedCampaign open_campaign_folder(const std::string& out, const CampaignGrid& requested, bool extend) {
  const fs::path dir(out), record = dir / "campaign.json";
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw std::runtime_error("--out " + out + " exists and is not a folder");
  const auto not_a_campaign = [&] {
    return std::runtime_error("--out " + out + " is not empty and holds no campaign.json (not a campaign folder)");
  };
  // Before the lock file is created in it, so that an unrelated folder is left as it was.
  if (fs::exists(dir, error) && !fs::exists(record, error) && !fs::exists(dir / kCampaignLockName, error) &&
      holds_other_files(dir))
    throw not_a_campaign();
  fs::create_directories(dir, error);
  if (error) throw std::runtime_error("cannot create --out folder " + out + ": " + error.message());
  CampaignLock lock(out);

  CampaignGrid grid = requested;
  nlohmann::json recorded;
  if (fs::exists(record, error)) {
    std::ifstream in(record);
    recorded = nlohmann::json::parse(in, nullptr, false);
    if (recorded.is_discarded()) throw std::runtime_error("cannot read " + record.string() + ": not valid JSON");
    try {
      grid = reconcile(grid_from_json(recorded), requested, extend);
    } catch (const std::invalid_argument& mismatch) {
      throw std::runtime_error(out + ": " + mismatch.what());
    }
  } else if (holds_other_files(dir)) {
    throw not_a_campaign();
  }
  // Rewritten only when it changes, so that resuming touches nothing.
  if (grid_json(grid) != recorded) write_file_atomically(record.string(), grid_json(grid).dump(2) + "\n");
  return {std::move(lock), grid};
}

}  // namespace serene
