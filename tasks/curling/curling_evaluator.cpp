#include "tasks/curling/curling_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/parallel.hpp"
#include "engine/reward_areas.hpp"
#include "tasks/curling/box2d_table.hpp"
#include "tasks/curling/soa_tables.hpp"

namespace serene::curling {

namespace {
// Episodes a thread takes at a time. Box2D keeps one world per episode of a
// slice; the SoA tables of a slice share one structure of arrays.
constexpr std::size_t kBox2dSliceSize = 4;
constexpr std::size_t kSoaSliceSize = 8;
}  // namespace

// A slice of Box2D worlds behind the SoA tables' interface.
class Box2dSlice {
 public:
  explicit Box2dSlice(std::size_t count) {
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

Backend parse_backend(const std::string& name) {
  if (name == "soa") return Backend::soa;
  if (name == "box2d") return Backend::box2d;
  throw std::invalid_argument("unknown curling backend '" + name + "' (expected soa or box2d)");
}

const char* backend_name(Backend backend) { return backend == Backend::soa ? "soa" : "box2d"; }

CurlingEvaluator::CurlingEvaluator(const CurlingSettings& settings) : settings_(settings), controller_(kNetwork) {
  if (settings.episode_steps < 1) throw std::invalid_argument("episode steps must be positive");
  problem_.genome_size = controller_.genome_size();
  problem_.bd_lower = {kBdLower, kBdLower};
  problem_.bd_upper = {kBdUpper, kBdUpper};
  problem_.reward_areas = static_cast<int>(kRewardAreas.size());
}

CurlingEvaluator::~CurlingEvaluator() = default;

void CurlingEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  if (genomes.genome_size() != problem_.genome_size)
    throw std::invalid_argument("curling genomes need " + std::to_string(problem_.genome_size) + " genes, got " +
                                std::to_string(genomes.genome_size()));
  out.resize(genomes.rows(), 0);
  const bool soa = settings_.backend == Backend::soa;
  const std::size_t slice_size = soa ? kSoaSliceSize : kBox2dSliceSize;
  const std::size_t slices = (genomes.rows() + slice_size - 1) / slice_size;
  // Each slice gets its own tables (the last one may be short), built before
  // the threads start.
  for (std::size_t s = 0; s < slices; ++s) {
    const std::size_t count = std::min(slice_size, genomes.rows() - s * slice_size);
    if (soa) {
      if (soa_slices_.size() <= s) soa_slices_.resize(s + 1);
      if (!soa_slices_[s] || soa_slices_[s]->size() != count) soa_slices_[s] = std::make_unique<SoaTables>(count);
    } else {
      if (box2d_slices_.size() <= s) box2d_slices_.resize(s + 1);
      if (!box2d_slices_[s] || box2d_slices_[s]->size() != count)
        box2d_slices_[s] = std::make_unique<Box2dSlice>(count);
    }
  }
  parallel_for_tiles(genomes.rows(), slice_size, settings_.threads, [&](std::size_t begin, std::size_t) {
    if (soa)
      run_slice(*soa_slices_[begin / slice_size], genomes, begin, out);
    else
      run_slice(*box2d_slices_[begin / slice_size], genomes, begin, out);
  });
}

template <class Tables>
void CurlingEvaluator::run_slice(Tables& tables, const GenomeMatrix& genomes, std::size_t begin,
                                 Evaluations& out) const {
  const std::size_t count = tables.size(), genome_size = genomes.genome_size();
  std::vector<double> scratch(controller_.batch_scratch_size(count));
  std::vector<double> observations(count * kObservationSize);
  std::vector<double> actions(count * kActionSize);
  // The tables still moving, their genomes and observations packed in that
  // order: a settled table is at rest for the rest of the episode, so it
  // leaves the batch, controller included.
  std::vector<std::size_t> moving(count);
  std::vector<double> moving_genomes(genomes.row(begin), genomes.row(begin) + count * genome_size);
  tables.reset();
  for (std::size_t i = 0; i < count; ++i) {
    moving[i] = i;
    tables.observe(i, &observations[i * kObservationSize]);
  }
  for (int step = 0; step < settings_.episode_steps && !moving.empty(); ++step) {
    controller_.forward_batch(moving_genomes.data(), genome_size, moving.size(), observations.data(), actions.data(),
                              scratch.data());
    std::size_t kept = 0;
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const std::size_t i = moving[k];
      tables.step(i, &actions[k * kActionSize]);
      if (tables.settled(i)) continue;
      tables.observe(i, &observations[kept * kObservationSize]);
      if (kept != k)
        std::copy_n(&moving_genomes[k * genome_size], genome_size, &moving_genomes[kept * genome_size]);
      moving[kept++] = i;
    }
    moving.resize(kept);
  }
  for (std::size_t i = 0; i < count; ++i) {
    double observation[kObservationSize];
    tables.observe(i, observation);
    for (int k = 0; k < kObservationSize; ++k)
      if (!std::isfinite(observation[k]))
        throw std::runtime_error("curling: non-finite simulation state for genome " + std::to_string(begin + i));
    const std::size_t row = begin + i;
    out.bd[2 * row] = observation[0];
    out.bd[2 * row + 1] = observation[1];
    const RewardOutcome outcome = score_point(kRewardAreas, observation[0], observation[1]);
    out.reward[row] = outcome.reward;
    out.area[row] = outcome.area;
  }
}

}  // namespace serene::curling
