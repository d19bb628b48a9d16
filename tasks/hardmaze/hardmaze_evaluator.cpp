#include "tasks/hardmaze/hardmaze_evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/parallel.hpp"
#include "engine/reward_areas.hpp"
#include "tasks/hardmaze/maze_batch.hpp"

namespace serene::hardmaze {

namespace {
// Robots a thread steps together for a whole episode.
constexpr std::size_t kSliceSize = 8;
}  // namespace

HardmazeEvaluator::HardmazeEvaluator(std::shared_ptr<const MazeMap> map, const HardmazeSettings& settings)
    : map_(std::move(map)), settings_(settings), controller_(kNetwork) {
  if (settings.episode_steps < 1) throw std::invalid_argument("episode steps must be positive");
  problem_.genome_size = controller_.genome_size();
  problem_.bd_lower = {kBdLower, kBdLower};
  problem_.bd_upper = {kBdUpper, kBdUpper};
  problem_.reward_areas = static_cast<int>(kRewardAreas.size());
}

void HardmazeEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  if (genomes.genome_size() != problem_.genome_size)
    throw std::invalid_argument("hardmaze genomes need " + std::to_string(problem_.genome_size) +
                                " genes, got " + std::to_string(genomes.genome_size()));
  out.resize(genomes.rows(), final_state_columns().size());
  parallel_for_tiles(genomes.rows(), kSliceSize, settings_.threads,
                     [&](std::size_t begin, std::size_t end) { run_slice(genomes, begin, end, out); });
}

void HardmazeEvaluator::run_slice(const GenomeMatrix& genomes, std::size_t begin, std::size_t end,
                                  Evaluations& out) const {
  MazeBatch robots(*map_, end - begin);
  const std::size_t count = robots.size();
  std::vector<double> scratch(controller_.batch_scratch_size(count));
  std::vector<double> observations(count * kObservationSize), actions(count * 2);
  for (int step = 0; step < settings_.episode_steps; ++step) {
    for (std::size_t k = 0; k < count; ++k) robots.observe(k, &observations[k * kObservationSize]);
    controller_.forward_batch(genomes.row(begin), genomes.genome_size(), count, observations.data(), actions.data(),
                              scratch.data());
    for (std::size_t k = 0; k < count; ++k) robots.step(k, &actions[k * 2]);
  }
  const double world = kWorldSize;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const std::size_t i = begin + k;
    const Pose pose = robots.pose(k);
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
      throw std::runtime_error("hardmaze: non-finite pose for genome " + std::to_string(i));
    out.bd[2 * i] = pose.x / world;
    out.bd[2 * i + 1] = pose.y / world;
    const RewardOutcome outcome = score_point(kRewardAreas, pose.x, pose.y);
    out.reward[i] = outcome.reward;
    out.area[i] = outcome.area;
    double* state = &out.final_state[i * 3];
    state[0] = pose.x;
    state[1] = pose.y;
    state[2] = pose.theta;
  }
}

}  // namespace serene::hardmaze
