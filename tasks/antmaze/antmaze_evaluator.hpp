#pragma once
// Batch evaluation of ant-maze policies: the task side of the seam. One
// shared model; one simulator per thread, reused for every episode that
// thread runs; each episode runs on one thread from start to end.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/episode_runner.hpp"
#include "engine/evaluation.hpp"
#include "tasks/antmaze/ant_model.hpp"
#include "tasks/antmaze/ant_simulator.hpp"
#include "tasks/antmaze/antmaze_spec.hpp"
#include "tasks/antmaze/reset_noise.hpp"

namespace serene::antmaze {

struct AntmazeSettings {
  int episode_steps = kEpisodeSteps;
  int threads = 1;
  MathMode math = MathMode::exact;  // the controller's exp (MuJoCo's own math stays)
  bool reset_noise = true;  // the original's; off: every episode starts at qpos0, at rest
  std::uint64_t seed = 1;   // the run seed, which fixes the reset noise
};

class AntBatch;

class AntmazeEvaluator : public BatchEvaluator {
 public:
  AntmazeEvaluator(std::shared_ptr<const AntModel> model, const AntmazeSettings& settings);
  ~AntmazeEvaluator() override;

  const ProblemInfo& problem() const override { return problem_; }
  // The torso's final world position.
  std::vector<std::string> final_state_columns() const override { return {"x", "y"}; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  EpisodeRunner<AntBatch> runner_;  // its batches share the model and the reset noise
  ProblemInfo problem_;
};

}  // namespace serene::antmaze
