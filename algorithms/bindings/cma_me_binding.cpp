#include <string>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/bindings/map_elites_shared.hpp"
#include "algorithms/bindings/setting_kinds.hpp"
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
  require_physical_memory(bytes, "--cmame-emitters " + std::to_string(cma_me.emitters) + " and --cmame-population " +
                                     std::to_string(cma_me.population) + " on " + std::to_string(genome_size) +
                                     " genes");
}

}  // namespace

// Its own settings are CmaMeSettings; it seeds its grid as MAP-Elites does,
// with MapElitesSettings::initial (--me-initial).
AlgorithmBinding cma_me_binding() {
  using S = CmaMeSettings;
  AlgorithmBinding binding;
  binding.name = "cmame";
  binding.settings = {
      map_elites_initial_setting(),
      whole_setting({"--cmame-emitters", "cma_me", "emitters", "CMA-ME: optimizing emitters", ""},
                    in_plugin(&S::emitters), 1),
      whole_setting({"--cmame-population", "cma_me", "population", "CMA-ME: population lambda of each emitter's CMA-ES",
                     "λ"},
                    in_plugin(&S::population), 2),
      positive_real_setting({"--cmame-sigma0", "cma_me", "sigma0", "CMA-ME: CMA-ES step size at each emitter (re)start",
                             "σ0"},
                            in_plugin(&S::sigma0)),
      choice_setting({"--cmame-ranking", "cma_me", "ranking",
                      "CMA-ME: how an emitter ranks its samples and restarts; fontaine: by reward, on CMA-ES's stops "
                      "(the paper's optimizing emitter), released: by reward, when none would be stored, "
                      "entered-first: samples that entered the grid first",
                      ""},
                     in_plugin(&S::ranking), kRankings),
  };
  for (Setting<PluginSettings>& setting : grid_settings()) binding.settings.push_back(std::move(setting));
  binding.resolve = record_grid_cells;
  binding.make = [](const AlgorithmSettings& shared, const PluginSettings& own, std::size_t genome_size) {
    require_memory_for(own.value<CmaMeSettings>(), genome_size);
    return std::unique_ptr<Algorithm>(
        new CmaMe(shared, own.value<MapElitesSettings>(), own.value<CmaMeSettings>(), genome_size));
  };
  return binding;
}

}  // namespace serene
