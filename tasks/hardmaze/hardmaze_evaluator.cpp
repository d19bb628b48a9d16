#include "tasks/hardmaze/hardmaze_evaluator.hpp"

#include <algorithm>
#include <iterator>

#include "engine/reward_areas.hpp"

namespace serene::hardmaze {

namespace {
// Robots a thread steps together for a whole episode.
constexpr std::size_t kTileSize = 8;
}  // namespace

HardmazeEvaluator::HardmazeEvaluator(std::shared_ptr<const MazeMap> map, const HardmazeTask& task,
                                     const HardmazeSettings& settings)
    : world_size_(static_cast<float>(task.world_size)),
      reward_areas_(task.reward_areas),
      runner_(task.network(),
              {"hardmaze", settings.episode_steps, settings.threads, kTileSize, BatchHome::per_tile, settings.math},
              [map = std::move(map), scene = MazeScene(task), math = settings.math](std::size_t count) {
                return std::make_unique<MazeBatch>(*map, scene, count, math);
              }),
      problem_(runner_.problem(kBdLower, kBdUpper, static_cast<int>(reward_areas_.size()))) {}

void HardmazeEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  runner_.run(genomes, final_state_columns().size(), out, [&](const MazeBatch& robots, std::size_t k, std::size_t row) {
    const Pose pose = robots.pose(k);
    const double state[] = {pose.x, pose.y, pose.theta};
    runner_.check_finite("pose", row, state, std::size(state));
    out.record(row, state[0] / world_size_, state[1] / world_size_, score_point(reward_areas_, state[0], state[1]));
    std::copy(std::begin(state), std::end(state), out.state(row));
  });
}

}  // namespace serene::hardmaze
