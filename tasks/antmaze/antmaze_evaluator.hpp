#pragma once
// Batch evaluation of ant-maze policies: the task side of the seam. One
// shared model. On MuJoCo, one simulator per thread, reused for every
// episode that thread runs; on the SoA backend, one batch of ants per tile,
// stepped in lockstep. Each episode runs on one thread from start to end.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/episode_runner.hpp"
#include "engine/evaluation.hpp"
#include "engine/named_values.hpp"
#include "tasks/antmaze/ant_model.hpp"
#include "tasks/antmaze/ant_simulator.hpp"
#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/reset_noise.hpp"

namespace serene::antmaze {

namespace soa {
class SoaAntBatch;
class SoaAntModel;
}  // namespace soa

// The physics: the project's own SoA backend, or MuJoCo 2.2.2 (the reference).
enum class Backend { soa, mujoco };
extern const NamedValues<Backend> kBackends;  // --backend's names

struct AntmazeSettings {
  Backend backend = Backend::mujoco;
  int episode_steps = kEpisodeSteps;
  int threads = 1;
  MathMode math = MathMode::exact;  // the controller's exp (MuJoCo's own math stays)
  bool reset_noise = true;  // the original's; off: every episode starts at qpos0, at rest
  std::uint64_t seed = 1;   // the run seed, which fixes the reset noise
};

class AntBatch;

class AntmazeEvaluator : public BatchEvaluator {
 public:
  // Throws std::runtime_error, naming the feature, if the SoA backend is
  // asked for a model it does not simulate.
  AntmazeEvaluator(std::shared_ptr<const AntModel> model, const AntmazeSettings& settings);
  ~AntmazeEvaluator() override;

  const ProblemInfo& problem() const override { return problem_; }
  // The torso's final world position.
  std::vector<std::string> final_state_columns() const override { return {"x", "y"}; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  Backend backend_;
  std::optional<ResetNoise> noise_;
  std::shared_ptr<const soa::SoaAntModel> soa_model_;  // with the SoA backend
  EpisodeRunner<AntBatch> mujoco_;  // its batches share the model and the reset noise
  EpisodeRunner<soa::SoaAntBatch> soa_;
  ProblemInfo problem_;
};

}  // namespace serene::antmaze
