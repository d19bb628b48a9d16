#include "tasks/curling/curling_evaluator.hpp"

#include <stdexcept>

#include "engine/reward_areas.hpp"
#include "tasks/curling/box2d_table.hpp"
#include "tasks/curling/soa_tables.hpp"

namespace serene::curling {

namespace {
// Episodes a thread takes at a time. Box2D keeps one world per episode of a
// tile; the SoA tables of a tile share one structure of arrays.
constexpr std::size_t kBox2dTileSize = 4;
constexpr std::size_t kSoaTileSize = 8;
}  // namespace

// A tile of Box2D worlds behind the SoA tables' interface.
class Box2dTile {
 public:
  explicit Box2dTile(std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) tables_.push_back(std::make_unique<Box2dTable>());
  }
  std::size_t size() const { return tables_.size(); }
  void reset() {
    for (auto& table : tables_) table->reset();
  }
  void observe(std::size_t i, double* observation) const { tables_[i]->observe(observation); }
  void step(std::size_t i, const double* actions) { tables_[i]->step(actions); }
  // Box2D gives no such guarantee: its worlds always step.
  bool settled(std::size_t) const { return false; }

 private:
  std::vector<std::unique_ptr<Box2dTable>> tables_;
};

const NamedValues<Backend> kBackends = {{"soa", Backend::soa}, {"box2d", Backend::box2d}};

CurlingEvaluator::CurlingEvaluator(const CurlingSettings& settings)
    : backend_(settings.backend),
      reward_areas_(settings.reward_areas),
      soa_(kNetwork, {"curling", settings.episode_steps, settings.threads, kSoaTileSize, BatchHome::per_tile, settings.math},
           [](std::size_t count) { return std::make_unique<SoaTables>(count); }),
      box2d_(kNetwork,
             {"curling", settings.episode_steps, settings.threads, kBox2dTileSize, BatchHome::per_tile, settings.math},
             [](std::size_t count) { return std::make_unique<Box2dTile>(count); }),
      problem_(soa_.problem(kBdLower, kBdUpper, static_cast<int>(reward_areas_.size()))) {}

CurlingEvaluator::~CurlingEvaluator() = default;

void CurlingEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  if (backend_ == Backend::soa)
    run(soa_, genomes, out);
  else
    run(box2d_, genomes, out);
}

template <class Tables>
void CurlingEvaluator::run(EpisodeRunner<Tables>& runner, const GenomeMatrix& genomes, Evaluations& out) {
  runner.run(genomes, 0, out, [&](const Tables& tables, std::size_t k, std::size_t row) {
    double observation[kObservationSize];
    tables.observe(k, observation);
    runner.check_finite("simulation state", row, observation, kObservationSize);
    out.record(row, observation[0], observation[1], score_point(reward_areas_, observation[0], observation[1]));
  });
}

}  // namespace serene::curling
