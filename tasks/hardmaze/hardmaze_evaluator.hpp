#pragma once
// Batch evaluation of HardMaze policies: the task side of the seam.
#include <memory>
#include <string>
#include <vector>

#include "engine/episode_runner.hpp"
#include "engine/evaluation.hpp"
#include "tasks/hardmaze/hardmaze_spec.hpp"
#include "tasks/hardmaze/hardmaze_task.hpp"
#include "tasks/hardmaze/maze_batch.hpp"
#include "tasks/hardmaze/maze_map.hpp"

namespace serene::hardmaze {

struct HardmazeSettings {
  int episode_steps = kEpisodeSteps;
  int threads = 1;
  MathMode math = MathMode::exact;
};

class HardmazeEvaluator : public BatchEvaluator {
 public:
  // `map` must be the task's (read_maze_map(path, task)).
  HardmazeEvaluator(std::shared_ptr<const MazeMap> map, const HardmazeTask& task, const HardmazeSettings& settings);

  const ProblemInfo& problem() const override { return problem_; }
  // The final world pose (y down, theta in (-pi, pi]).
  std::vector<std::string> final_state_columns() const override { return {"x", "y", "theta"}; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override;

 private:
  double world_size_;
  std::vector<RewardArea> reward_areas_;
  EpisodeRunner<MazeBatch> runner_;  // its batches share the map
  ProblemInfo problem_;
};

}  // namespace serene::hardmaze
