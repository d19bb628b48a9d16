#include "python/src/kept_run.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/files/atomic_file.hpp"
#include "experiment/output/output_dir.hpp"
#include "experiment/output/run_files.hpp"
#include "experiment/output/run_results.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/run/settings_differences.hpp"

namespace serene {

namespace {

using json = nlohmann::json;

Checkpoint checkpoint_of(const AskTellRun& run, const json& config) {
  return Checkpoint{config.at("task").get<std::string>(), config.at("algorithm").get<std::string>(),
                    result_settings(config).dump(), 0.0, run.journal()};
}

// Whether `dir` holds an earlier state of this run: its config.json is `config`.
bool holds_this_run(const std::filesystem::path& dir, const json& config) {
  std::ifstream in(dir / "config.json");
  return in && json::parse(in, nullptr, false) == config;
}

}  // namespace

void save_run_folder(const AskTellRun& run, const std::string& folder, const json& config, bool overwrite) {
  const Algorithm& algorithm = run.algorithm();  // refused while the algorithm works
  const MetricsLog& log = run.metrics();
  const std::filesystem::path dir(folder);
  // An earlier state of this run keeps its files until each is replaced, checkpoint.bin
  // last, so that a save cut short leaves the earlier checkpoint (serene.run's checkpoints).
  const bool this_run = holds_this_run(dir, config);
  prepare_output_dir(folder, overwrite || this_run);
  const ExclusiveLock lock = lock_run_folder(folder);
  if (this_run) {
    if (!run.done()) std::filesystem::remove(dir / "summary.json");
  } else if (std::filesystem::exists(dir / "config.json")) {
    remove_earlier_run(folder);
  }
  write_file_atomically((dir / "config.json").string(), config.dump(2) + "\n");
  write_file_atomically((dir / "metrics.csv").string(),
                        metrics_csv(log.rows(), run.problem().reward_areas, log.phase_names()));
  json archives = write_archives_and_tables(folder, algorithm, log);
  if (run.done()) {
    json summary = results_summary(log, algorithm, std::move(archives));
    for (const char* field : {"task", "algorithm", "seed"}) summary[field] = config.at(field);
    write_file_atomically((dir / "summary.json").string(), summary.dump(2) + "\n");
  }
  write_checkpoint((dir / kCheckpointFileName).string(), checkpoint_of(run, config));
}

std::string encode_run_checkpoint(const AskTellRun& run, const json& config) {
  return encode_checkpoint(checkpoint_of(run, config));
}

void resume_saved_run(AskTellRun& run, const std::string& checkpoint, const json& config, const json& rebuilt,
                      const AskTellRun::Poll& poll) {
  Checkpoint saved;
  try {
    saved = decode_checkpoint(checkpoint, run.problem().bd_dims());
  } catch (const CheckpointError& error) {
    throw std::invalid_argument(error.what());
  }
  const json stored = json::parse(saved.settings, nullptr, false);
  if (stored.is_discarded()) throw std::invalid_argument("the checkpoint is corrupt (its settings are not JSON)");
  std::string differences = settings_differences(stored, result_settings(config), "checkpoint", "config.json");
  if (!differences.empty()) throw std::invalid_argument("config.json disagrees with the checkpoint: " + differences);
  json expected = config;
  expected.update(rebuilt);
  differences = settings_differences(result_settings(config), result_settings(expected), "config.json", "now");
  if (!differences.empty())
    throw std::invalid_argument("this build resolves the run's settings otherwise: " + differences);
  check_journal_outcomes(saved.journal, run.problem(), run.budget());
  run.resume(std::move(saved.journal), poll);
}

}  // namespace serene
