#pragma once
// What CMA-ME, built on MAP-Elites' grid, shares with ME's binding: the
// settings --me-initial (the random genomes that seed the grid) and --grid,
// --cells, --centroids (its cells), and the grid's record in config.json's
// "map_elites".
#include <nlohmann/json.hpp>

#include "algorithms/bindings/setting.hpp"
#include "engine/evaluation.hpp"
#include "engine/plugin_settings.hpp"

namespace serene {

Setting<PluginSettings> map_elites_initial_setting();
SettingsSchema<PluginSettings> grid_settings();

// Checks the grid's settings against `problem` (archive_grid.hpp) and records
// a regular grid's cells per axis, which by default follow from the BD's
// dimensions, or a CVT's centroids.
void record_grid_cells(const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings);

}  // namespace serene
