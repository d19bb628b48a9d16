#include "experiment/output/run_results.hpp"

#include <filesystem>

#include "experiment/files/atomic_file.hpp"
#include "experiment/output/run_files.hpp"

namespace serene {

using json = nlohmann::json;

json write_archives_and_tables(const std::string& dir, const Algorithm& algorithm, const MetricsLog& metrics) {
  const std::filesystem::path folder(dir);
  json archives = json::object();
  for (const NamedArchive& archive : algorithm.archives()) {
    write_file_atomically((folder / (archive.name + ".csv")).string(), policies_csv(*archive.policies));
    const std::vector<long> counts = cell_counts(metrics.metrics().grid(), *archive.policies);
    archives[archive.name] = {{"size", archive.policies->size()},
                              {"coverage", coverage(counts)},
                              {"uniformity", uniformity(counts)}};
  }
  for (const NamedTable& table : algorithm.tables())
    write_file_atomically((folder / (table.name + ".csv")).string(), table_csv(table));
  return archives;
}

json results_summary(const MetricsLog& metrics, const Algorithm& algorithm, json archives) {
  const MetricsRow& row = metrics.rows().back();
  json summary = {{"evaluations", row.evaluations},
                  {"coverage", row.coverage},
                  {"coverage_exploration", row.coverage_exploration},
                  {"uniformity", row.uniformity},
                  {"max_reward_per_area", row.max_reward},
                  {"max_reward_archive_per_area", row.max_reward_archive},
                  {"qd_score", row.qd_score},
                  {"evals_exploration", row.evals_exploration},
                  {"evals_per_area", row.evals_area}};
  if (!metrics.phase_names().empty()) {
    json phases = json::object();
    for (std::size_t p = 0; p < metrics.phase_names().size(); ++p) phases[metrics.phase_names()[p]] = row.evals_phase[p];
    summary["evals_per_phase"] = phases;
  }
  const std::vector<NamedValue> details = algorithm.summary();
  if (!details.empty()) {
    json values = json::object();
    for (const NamedValue& value : details) values[value.name] = value.value;
    summary["algorithm_summary"] = values;
  }
  summary["archives"] = std::move(archives);
  return summary;
}

}  // namespace serene
