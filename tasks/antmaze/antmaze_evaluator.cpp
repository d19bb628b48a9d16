#include "tasks/antmaze/antmaze_evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/reward_areas.hpp"
#include "tasks/antmaze/soa_ant_batch.hpp"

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

const NamedValues<Backend> kBackends = {{"soa", Backend::soa}, {"mujoco", Backend::mujoco}};

namespace {

// Ants a thread steps together on the SoA backend.
constexpr std::size_t kSoaTileSize = 8;

// On MuJoCo, episodes cost the same (no early end), but one per tile keeps
// the threads busy to the end of a batch of any size. MuJoCo's data is too
// big to keep one per tile: each thread reuses its own.
EpisodeSettings mujoco_settings(const AntmazeSettings& settings) {
  return {"antmaze", settings.episode_steps, settings.threads, 1, BatchHome::per_thread, settings.math};
}
EpisodeSettings soa_settings(const AntmazeSettings& settings) {
  return {"antmaze", settings.episode_steps, settings.threads, kSoaTileSize, BatchHome::per_tile, settings.math};
}

void record(Evaluations& out, std::size_t row, double x, double y) {
  out.record(row, to_bd(x), to_bd(y), score_point(kRewardAreas, x, y));
  out.state(row)[0] = x;
  out.state(row)[1] = y;
}

}  // namespace

AntmazeEvaluator::AntmazeEvaluator(std::shared_ptr<const AntModel> model, const AntmazeSettings& settings)
    : backend_(settings.backend),
      noise_(settings.reset_noise ? std::optional<ResetNoise>(draw_reset_noise(settings.seed)) : std::nullopt),
      soa_model_(settings.backend == Backend::soa ? std::make_shared<const soa::SoaAntModel>(*model->compiled())
                                                   : nullptr),
      mujoco_(kNetwork, mujoco_settings(settings),
              [model, noise = noise_](std::size_t) { return std::make_unique<AntBatch>(*model, noise); }),
      soa_(kNetwork, soa_settings(settings),
           [this](std::size_t count) {
             return std::make_unique<soa::SoaAntBatch>(soa_model_, count, noise_ ? &*noise_ : nullptr, kFrameSkip);
           }),
      problem_(mujoco_.problem(kBdLower, kBdUpper, static_cast<int>(kRewardAreas.size()))) {}

AntmazeEvaluator::~AntmazeEvaluator() = default;

void AntmazeEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  const std::size_t columns = final_state_columns().size();
  if (backend_ == Backend::soa) {
    soa_.run(genomes, columns, out, [&](const soa::SoaAntBatch& batch, std::size_t k, std::size_t row) {
      if (batch.diverged(k))
        throw std::runtime_error("antmaze: the simulation of genome " + std::to_string(row) +
                                 " diverged (a state value became non-finite or larger than 1e10, where MuJoCo "
                                 "would reset the state)");
      record(out, row, batch.torso_x(k), batch.torso_y(k));
    });
    return;
  }
  mujoco_.run(genomes, columns, out, [&](const AntBatch& batch, std::size_t, std::size_t row) {
    const AntSimulator& ant = batch.ant();
    const double x = ant.torso_x(), y = ant.torso_y();
    if (ant.diverged() || !std::isfinite(x) || !std::isfinite(y))
      throw std::runtime_error("antmaze: the simulation of genome " + std::to_string(row) +
                               " became unstable (MuJoCo met a NaN, Inf or huge value in its state or controls)");
    record(out, row, x, y);
  });
}

}  // namespace serene::antmaze
