#pragma once
// The results a run leaves in its folder besides config.json, metrics.csv
// and the checkpoint: its archives, the algorithm's own tables and the
// record summary.json builds on (docs/cli.md, "Run folder"). The task
// binaries write them once the algorithm has returned; the Python module
// whenever a run is saved.
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/algorithm.hpp"
#include "experiment/metrics/metrics_log.hpp"

namespace serene {

// Writes <archive name>.csv for each archive and <table name>.csv for each
// of the algorithm's tables into `dir`, atomically; returns summary.json's
// "archives": each archive's size, coverage and uniformity.
nlohmann::json write_archives_and_tables(const std::string& dir, const Algorithm& algorithm, const MetricsLog& metrics);

// summary.json's figures of a finished run: its last metrics row, the
// evaluations per phase, the algorithm's summary and `archives` (above). The
// caller adds the run's identity and timing.
nlohmann::json results_summary(const MetricsLog& metrics, const Algorithm& algorithm, nlohmann::json archives);

}  // namespace serene
