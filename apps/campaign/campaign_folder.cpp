#include "apps/campaign/campaign_folder.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiment/atomic_file.hpp"

namespace serene {

namespace fs = std::filesystem;

std::string run_folder_path(const std::string& out, const RunSpec& run) {
  return (fs::path(out) / run.task / run.algorithm / ("seed_" + std::to_string(run.seed))).string();
}

CampaignGrid open_campaign_folder(const std::string& out, const CampaignGrid& requested, bool extend) {
  const fs::path record = fs::path(out) / "campaign.json";
  std::error_code error;
  if (fs::exists(out, error) && !fs::is_directory(out, error))
    throw std::runtime_error("--out " + out + " exists and is not a folder");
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
  } else if (fs::exists(out, error) && !fs::is_empty(out, error)) {
    throw std::runtime_error("--out " + out + " is not empty and holds no campaign.json (not a campaign folder)");
  } else if (!fs::exists(out, error) && !fs::create_directories(out, error)) {
    throw std::runtime_error("cannot create --out folder " + out + ": " + error.message());
  }
  // Rewritten only when it changes, so that resuming touches nothing.
  if (grid_json(grid) != recorded) write_file_atomically(record.string(), grid_json(grid).dump(2) + "\n");
  return grid;
}

}  // namespace serene
