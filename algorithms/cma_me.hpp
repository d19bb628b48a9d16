#pragma once
// CMA-ME (Fontaine et al. 2020; docs/spec.md §4) with optimizing emitters: the
// MAP-Elites grid is seeded with random genomes, then every generation each
// emitter draws its CMA-ES samples, all of them are evaluated as one batch
// and inserted into the grid together, and each emitter learns from how its
// own samples fared. An emitter restarts at a uniformly drawn elite when
// its ranking's rule says so (CmaMeRanking).
#include <map>
#include <optional>
#include <string>

#include "algorithms/algorithm.hpp"
#include "algorithms/grid_archive.hpp"
#include "algorithms/map_elites_settings.hpp"
#include "algorithms/optimizing_emitter.hpp"
#include "engine/random.hpp"

namespace serene {

class CmaMe : public Algorithm {
 public:
  // Of `map_elites`, only `initial` (the grid's seeding) applies.
  CmaMe(const AlgorithmSettings& shared, const MapElitesSettings& map_elites, const CmaMeSettings& cma_me,
        std::size_t genome_size);

  void run(EvaluationBudget& budget) override;
  // "elite_archive": the grid's elites in cell order, at every moment of the
  // run (empty before it).
  std::vector<NamedArchive> archives() const override {
    return {{"elite_archive", grid_ ? &grid_->elites() : &no_elites_}};
  }
  // elites, restarts, and restarts_<reason> for each reason met.
  std::vector<NamedValue> summary() const override;

  const GridArchive& grid() const;
  // Emitter restarts by reason ("nothing_entered", "nothing_stored" or a
  // CMA-ES stop); the first start of each emitter is not a restart.
  const std::map<std::string, long>& restarts() const { return restarts_; }
  long generations() const { return generations_; }

 private:
  MapElitesSettings map_elites_;
  CmaMeSettings cma_me_;
  std::size_t genome_size_;
  Random random_;
  std::optional<GridArchive> grid_;
  std::vector<OptimizingEmitter> emitters_;
  PolicySet batch_;
  PolicySet no_elites_;  // the archive before run()
  std::map<std::string, long> restarts_;
  long generations_ = 0;  // whole generations, every emitter told
};

}  // namespace serene
