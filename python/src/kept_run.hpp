#pragma once
// A Python run kept (docs/python.md, "Runs you keep"): written as the run
// folder a task binary writes, its state as checkpoint.bin's bytes, and a
// saved run continued from them. The state is the run's evaluation journal,
// as in a task binary's checkpoint: resuming replays it.
#include <nlohmann/json.hpp>
#include <string>

#include "python/src/ask_tell_run.hpp"

namespace serene {

// Writes `folder` as of the last batch told: config.json (`config`, the
// whole record), metrics.csv, the archives, the algorithm's tables,
// summary.json once the run is done (without timing, which a Python run does
// not measure), and checkpoint.bin last. Refuses a folder with files in it
// unless it holds this run (its config.json is `config`), whose files are
// replaced one by one, checkpoint.bin last, or `overwrite`, which replaces its
// run as --overwrite does. Throws std::runtime_error.
void save_run_folder(const AskTellRun& run, const std::string& folder, const nlohmann::json& config, bool overwrite);

// checkpoint.bin's bytes of the run whose config.json is `config`.
std::string encode_run_checkpoint(const AskTellRun& run, const nlohmann::json& config);

// Continues, in `run` (not started, built from `config`), the saved run whose
// config.json is `config` and checkpoint `checkpoint`. `rebuilt` is what
// `run` records of itself: config.json's fields must be those. Throws
// std::invalid_argument (ValueError) for a checkpoint that is not this run's
// (another config.json, settings this build resolves otherwise, outcomes no
// run gives), and what AskTellRun::resume throws.
void resume_saved_run(AskTellRun& run, const std::string& checkpoint, const nlohmann::json& config,
                      const nlohmann::json& rebuilt, const AskTellRun::Poll& poll);

}  // namespace serene
