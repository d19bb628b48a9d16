#pragma once
// Whether two run folders, or two campaign folders, hold the same results,
// however they were run (one process, ranks, nodes, stopped and resumed).
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/folder_snapshot.hpp"
#include "support/task_binary_test.hpp"

namespace serene::testing {

inline nlohmann::json json_without(const std::filesystem::path& file, std::initializer_list<const char*> keys) {
  nlohmann::json value = nlohmann::json::parse(slurp(file));
  for (const char* key : keys) value.erase(key);
  return value;
}

// One run's folders: the same files, every CSV byte for byte, summary.json
// but for its timings, config.json but for threads and ranks.
inline void expect_same_run_folder(const std::filesystem::path& folder, const std::filesystem::path& reference) {
  std::set<std::string> names, reference_names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  for (const auto& entry : std::filesystem::directory_iterator(reference))
    reference_names.insert(entry.path().filename().string());
  EXPECT_EQ(names, reference_names);
  EXPECT_EQ(folder_contents(folder, ".csv"), folder_contents(reference, ".csv"));
  const auto timings = {"wall_seconds", "evaluation_seconds", "evaluations_per_second"};
  EXPECT_EQ(json_without(folder / "summary.json", timings), json_without(reference / "summary.json", timings));
  EXPECT_EQ(json_without(folder / "config.json", {"threads", "ranks"}),
            json_without(reference / "config.json", {"threads", "ranks"}));
}

// One campaign's folders: every CSV, every config.json, campaign.json.
inline void expect_same_campaign_folder(const std::filesystem::path& folder, const std::filesystem::path& reference) {
  EXPECT_EQ(folder_contents(folder, ".csv"), folder_contents(reference, ".csv"));
  EXPECT_EQ(folder_contents(folder, "config.json"), folder_contents(reference, "config.json"));
  EXPECT_EQ(slurp(folder / "campaign.json"), slurp(reference / "campaign.json"));
}

}  // namespace serene::testing
