#pragma once
// Batch evaluation of arm policies: the task side of the seam.
#include <string>
#include <vector>

#include "engine/episode_runner.hpp"
#include "engine/evaluation.hpp"
#include "engine/named_values.hpp"
#include "tasks/redarm/arm_batch.hpp"
#include "tasks/redarm/redarm_spec.hpp"

namespace serene::redarm {

// `final` (the paper's text): reward from the end effector at the end of the
// episode. `stop` (the released code): only an arm stopped by an illegal move
// inside an area is rewarded.
enum class RewardMode { final, stop };
extern const NamedValues<RewardMode> kRewardModes;  // --reward-mode's names

struct RedarmSettings {
  int episode_steps = kEpisodeSteps;
  RewardMode reward_mode = RewardMode::final;
  int threads = 1;
  MathMode math = MathMode::exact;
  std::vector<RewardArea> reward_areas = kRewardAreas;  // a task file may move them
};

class RedarmEvaluator : public BatchEvaluator {
 public:
  explicit RedarmEvaluator(const RedarmSettings& settings);

  const ProblemInfo& problem() const override { return problem_; }
  std::vector<std::string> final_state_columns() const override { return {"stop_step"}; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  RewardMode reward_mode_;
  std::vector<RewardArea> reward_areas_;
  EpisodeRunner<ArmBatch> runner_;
  ProblemInfo problem_;
};

}  // namespace serene::redarm
