#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/map_elites_shared.hpp"
#include "algorithms/bindings/setting_kinds.hpp"
#include "algorithms/map_elites.hpp"

namespace serene {

Setting<PluginSettings> map_elites_initial_setting() {
  return whole_setting({"--me-initial", "map_elites", "initial",
                        "ME and CMA-ME: random N(0, 1) genomes that seed the grid", ""},
                       in_plugin(&MapElitesSettings::initial), 1);
}

void record_grid_cells(const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
  algorithm_settings["map_elites"]["grid_cells_per_axis"] = grid_cells_per_axis(problem.bd_dims());
}

AlgorithmBinding map_elites_binding() {
  AlgorithmBinding binding;
  binding.name = "me";
  binding.settings = {
      map_elites_initial_setting(),
      whole_setting({"--me-batch", "map_elites", "batch",
                     "ME: children per batch, each a --sigma mutation of a uniformly drawn elite", ""},
                    in_plugin(&MapElitesSettings::batch), 1),
  };
  binding.resolve = [](const PluginSettings&, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
    record_grid_cells(problem, algorithm_settings);
  };
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new MapElites(shared, own.value<MapElitesSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
