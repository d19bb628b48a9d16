#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/map_elites_shared.hpp"
#include "algorithms/bindings/setting_kinds.hpp"
#include "algorithms/archive_grid.hpp"
#include "algorithms/map_elites.hpp"

namespace serene {

Setting<PluginSettings> map_elites_initial_setting() {
  return whole_setting({"--me-initial", "map_elites", "initial",
                        "ME and CMA-ME: random N(0, 1) genomes that seed the grid", ""},
                       in_plugin(&MapElitesSettings::initial), 1);
}

SettingsSchema<PluginSettings> grid_settings() {
  using S = MapElitesSettings;
  static const NamedValues<GridKind> kinds = {{"regular", GridKind::regular}, {"cvt", GridKind::cvt}};
  return {
      recorded_only_when_set(choice_setting(
          {"--grid", "map_elites", "grid",
           "ME and CMA-ME: the archive's cells; regular: the same number along every axis (--cells), "
           "cvt: a centroidal Voronoi tessellation (--centroids), the same for every seed",
           ""},
          in_plugin(&S::grid), kinds)),
      recorded_only_when_set(whole_setting({"--cells", "map_elites", "cells",
                                            "ME and CMA-ME, --grid regular: cells per axis; 0: from the BD's "
                                            "dimensions (50 in 2-D)",
                                            ""},
                                           in_plugin(&S::cells), 0, 1 << 24)),
      recorded_only_when_set(whole_setting(
          {"--centroids", "map_elites", "centroids", "ME and CMA-ME, --grid cvt: cells (centroids)", ""},
          in_plugin(&S::centroids), 1, 20000)),
  };
}

void record_grid_cells(const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
  const MapElitesSettings settings = own.value<MapElitesSettings>();
  checked_archive_cells(problem, settings, problem.genome_size);
  if (settings.grid == GridKind::cvt)
    algorithm_settings["map_elites"]["centroids"] = settings.centroids;
  else
    algorithm_settings["map_elites"]["grid_cells_per_axis"] = regular_cells_per_axis(problem, settings);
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
  for (Setting<PluginSettings>& setting : grid_settings()) binding.settings.push_back(std::move(setting));
  binding.resolve = record_grid_cells;
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new MapElites(shared, own.value<MapElitesSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
