#include "tasks/antmaze/antmaze_evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/reward_areas.hpp"

namespace serene::antmaze {

// One ant episode at a time, on its thread's own simulator, behind the
// runner's batch interface.
class AntBatch {
 public:
  AntBatch(const AntModel& model, const std::optional<ResetNoise>& noise) : ant_(model), noise_(noise) {}
  std::size_t size() const { return 1; }
  void reset() { ant_.reset(noise_ ? &*noise_ : nullptr); }
  void observe(std::size_t, double* observation) const { ant_.observe(observation); }
  void step(std::size_t, const double* actions) { ant_.step(actions); }
  // MuJoCo's state is never known to be at rest: every episode runs to the end.
  bool settled(std::size_t) const { return false; }
  const AntSimulator& ant() const { return ant_; }

 private:
  AntSimulator ant_;
  std::optional<ResetNoise> noise_;
};

namespace {

// Episodes cost the same (no early end), but one per tile keeps the threads
// busy to the end of a batch of any size. MuJoCo's data is too big to keep
// one per tile: each thread reuses its own.
EpisodeSettings episode_settings(const AntmazeSettings& settings) {
  return {"antmaze", settings.episode_steps, settings.threads, 1, BatchHome::per_thread, settings.math};
}

EpisodeRunner<AntBatch>::MakeBatch ant_batches(std::shared_ptr<const AntModel> model,
                                               const AntmazeSettings& settings) {
  std::optional<ResetNoise> noise;
  if (settings.reset_noise) noise = draw_reset_noise(settings.seed);
  return [model = std::move(model), noise](std::size_t) { return std::make_unique<AntBatch>(*model, noise); };
}

}  // namespace

AntmazeEvaluator::AntmazeEvaluator(std::shared_ptr<const AntModel> model, const AntmazeSettings& settings)
    : runner_(kNetwork, episode_settings(settings), ant_batches(std::move(model), settings)),
      problem_(runner_.problem(kBdLower, kBdUpper, static_cast<int>(kRewardAreas.size()))) {}

AntmazeEvaluator::~AntmazeEvaluator() = default;

void AntmazeEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  runner_.run(genomes, final_state_columns().size(), out, [&](const AntBatch& batch, std::size_t, std::size_t row) {
    const AntSimulator& ant = batch.ant();
    const double x = ant.torso_x(), y = ant.torso_y();
    if (ant.diverged() || !std::isfinite(x) || !std::isfinite(y))
      throw std::runtime_error("antmaze: the simulation of genome " + std::to_string(row) +
                               " became unstable (MuJoCo met a NaN, Inf or huge value in its state or controls)");
    out.record(row, to_bd(x), to_bd(y), score_point(kRewardAreas, x, y));
    out.state(row)[0] = x;
    out.state(row)[1] = y;
  });
}

}  // namespace serene::antmaze
