#include <cmath>
#include <cstdio>
#include <string>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/named_option.hpp"
#include "algorithms/bindings/whole_number.hpp"
#include "algorithms/cma_me.hpp"
#include "engine/physical_memory.hpp"

namespace serene {

namespace {

const NamedValues<CmaMeRanking> kRankings = {{"fontaine", CmaMeRanking::fontaine},
                                             {"released", CmaMeRanking::released},
                                             {"entered-first", CmaMeRanking::entered_first}};

// CMA-ME holds every emitter's CMA-ES (its covariance and axes, n x n each,
// and its lambda samples) and the batch of all their samples from the start:
// sizes each in range may together need more memory than the machine has.
void require_memory_for(const CmaMeSettings& cma_me, std::size_t genome_size) {
  const double n = static_cast<double>(genome_size), lambda = cma_me.population;
  const double bytes = 8.0 * cma_me.emitters * (2 * n * n + 2 * n * lambda + lambda);
  const double machine = physical_memory_bytes();
  if (machine == 0 || bytes <= machine) return;
  const auto gigabytes = [](double amount) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g GB", amount / 1e9);
    return std::string(text);
  };
  throw std::invalid_argument("--cmame-emitters " + std::to_string(cma_me.emitters) + " and --cmame-population " +
                              std::to_string(cma_me.population) + " on " + std::to_string(genome_size) +
                              " genes need " + gigabytes(bytes) + " of memory, more than this machine's " +
                              gigabytes(machine));
}

}  // namespace

// Its own settings are CmaMeSettings; it seeds its grid as MAP-Elites does,
// with MapElitesSettings::initial (--me-initial, registered by ME's binding).
AlgorithmBinding cma_me_binding() {
  AlgorithmBinding binding;
  binding.name = "cmame";
  binding.add_options = [](CLI::App& app, PluginSettings& own) {
    CmaMeSettings& cma_me = own.get<CmaMeSettings>();
    app.add_option("--cmame-emitters", cma_me.emitters, "CMA-ME: optimizing emitters")
        ->transform(whole_number_in(1))
        ->capture_default_str();
    app.add_option("--cmame-population", cma_me.population, "CMA-ME: population lambda of each emitter's CMA-ES")
        ->transform(whole_number_in(2))
        ->capture_default_str();
    app.add_option("--cmame-sigma0", cma_me.sigma0, "CMA-ME: CMA-ES step size at each emitter (re)start")
        ->capture_default_str();
    add_named_option(app, "--cmame-ranking", cma_me.ranking, kRankings,
                     "CMA-ME: how an emitter ranks its samples and restarts; fontaine: by reward, on CMA-ES's stops "
                     "(the paper's optimizing emitter), released: by reward, when none would be stored, "
                     "entered-first: samples that entered the grid first");
  };
  binding.check = [](const PluginSettings& own) {
    const CmaMeSettings cma_me = own.value<CmaMeSettings>();
    if (cma_me.emitters < 1) throw std::invalid_argument("--cmame-emitters must be at least 1");
    if (cma_me.population < 2) throw std::invalid_argument("--cmame-population must be at least 2");
    if (!(cma_me.sigma0 > 0) || !std::isfinite(cma_me.sigma0))
      throw std::invalid_argument("--cmame-sigma0 must be a positive number");
  };
  binding.describe = [](const PluginSettings& own, const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
    const CmaMeSettings cma_me = own.value<CmaMeSettings>();
    algorithm_settings["map_elites"] = {{"grid_cells_per_axis", grid_cells_per_axis(problem.bd_dims())},
                                        {"initial", own.value<MapElitesSettings>().initial}};
    algorithm_settings["cma_me"] = {
        {"emitters", cma_me.emitters},
        {"population", cma_me.population},
        {"sigma0", cma_me.sigma0},
        {"ranking", name_of(kRankings, cma_me.ranking)}};
  };
  binding.read = [](const nlohmann::json& algorithm_settings, PluginSettings& own) {
    algorithm_settings.at("map_elites").at("initial").get_to(own.get<MapElitesSettings>().initial);
    const nlohmann::json& stored = algorithm_settings.at("cma_me");
    CmaMeSettings& cma_me = own.get<CmaMeSettings>();
    stored.at("emitters").get_to(cma_me.emitters);
    stored.at("population").get_to(cma_me.population);
    stored.at("sigma0").get_to(cma_me.sigma0);
    cma_me.ranking = value_named(kRankings, stored.at("ranking"), "ranking");
  };
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    require_memory_for(own.value<CmaMeSettings>(), genome_size);
    return std::unique_ptr<Algorithm>(
        new CmaMe(shared, own.value<MapElitesSettings>(), own.value<CmaMeSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
