#pragma once
// What CMA-ME, built on MAP-Elites' grid, shares with ME's binding: the
// setting --me-initial (the random genomes that seed the grid) and the grid's
// record in config.json's "map_elites".
#include <nlohmann/json.hpp>

#include "algorithms/bindings/setting.hpp"
#include "engine/evaluation.hpp"
#include "engine/plugin_settings.hpp"

namespace serene {

Setting<PluginSettings> map_elites_initial_setting();

// The grid's cells per axis, which follow from the BD's dimensions.
void record_grid_cells(const ProblemInfo& problem, nlohmann::json& algorithm_settings);

}  // namespace serene
