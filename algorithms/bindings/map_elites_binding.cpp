#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/whole_number.hpp"
#include "algorithms/map_elites.hpp"

namespace serene {

// Its settings, --me-initial and --me-batch, are MapElitesSettings; CMA-ME,
// built on MAP-Elites' grid, reads --me-initial too.
AlgorithmBinding map_elites_binding() {
  AlgorithmBinding binding;
  binding.name = "me";
  binding.add_options = [](CLI::App& app, PluginSettings& own) {
    MapElitesSettings& map_elites = own.get<MapElitesSettings>();
    app.add_option("--me-initial", map_elites.initial, "ME and CMA-ME: random N(0, 1) genomes that seed the grid")
        ->transform(whole_number_in(1))
        ->capture_default_str();
    app.add_option("--me-batch", map_elites.batch,
                   "ME: children per batch, each a --sigma mutation of a uniformly drawn elite")
        ->transform(whole_number_in(1))
        ->capture_default_str();
  };
  binding.check = [](const PluginSettings& own) {
    const MapElitesSettings map_elites = own.value<MapElitesSettings>();
    if (map_elites.initial < 1) throw std::invalid_argument("--me-initial must be at least 1");
    if (map_elites.batch < 1) throw std::invalid_argument("--me-batch must be at least 1");
  };
  binding.describe = [](const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
    const MapElitesSettings map_elites = own.value<MapElitesSettings>();
    algorithm_settings["map_elites"] = {
        {"grid_cells_per_axis", grid_cells_per_axis(problem.bd_dims())}, {"initial", map_elites.initial}, {"batch", map_elites.batch}};
  };
  binding.read = [](const nlohmann::json& algorithm_settings, PluginSettings& own) {
    const nlohmann::json& stored = algorithm_settings.at("map_elites");
    MapElitesSettings& map_elites = own.get<MapElitesSettings>();
    stored.at("initial").get_to(map_elites.initial);
    stored.at("batch").get_to(map_elites.batch);
  };
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    return std::unique_ptr<Algorithm>(new MapElites(shared, own.value<MapElitesSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
