#include "tasks/redarm/redarm_evaluator.hpp"

#include <iterator>
#include <stdexcept>

#include "engine/reward_areas.hpp"

namespace serene::redarm {

namespace {
// Arms a thread steps together: small enough to balance early stops across
// threads, large enough to amortise the tile set-up.
constexpr std::size_t kTileSize = 8;
}  // namespace

const NamedValues<RewardMode> kRewardModes = {{"final", RewardMode::final}, {"stop", RewardMode::stop}};

RedarmEvaluator::RedarmEvaluator(const RedarmSettings& settings)
    : reward_mode_(settings.reward_mode),
      reward_areas_(settings.reward_areas),
      runner_(kNetwork, {"redarm", settings.episode_steps, settings.threads, kTileSize, BatchHome::per_tile, settings.math},
              [math = settings.math](std::size_t count) { return std::make_unique<ArmBatch>(count, math); }),
      problem_(runner_.problem(kBdLower, kBdUpper, static_cast<int>(reward_areas_.size()))) {}

void RedarmEvaluator::evaluate(const GenomeMatrix& genomes, Evaluations& out) {
  runner_.run(genomes, final_state_columns().size(), out, [&](const ArmBatch& arms, std::size_t k, std::size_t row) {
    const double end[] = {arms.end_x(k), arms.end_y(k)};
    runner_.check_finite("end effector", row, end, std::size(end));
    const bool rewardable = reward_mode_ == RewardMode::final || !arms.running(k);
    out.record(row, end[0], end[1], rewardable ? score_point(reward_areas_, end[0], end[1]) : RewardOutcome{0.0, -1});
    out.state(row)[0] = arms.stop_step(k);
  });
}

}  // namespace serene::redarm
