// HardMaze throughput: whole episodes of a batch (controller + kinematics +
// collision + lasers), and each kernel alone.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "bench/random_genomes.hpp"
#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/hardmaze/maze_batch.hpp"

namespace serene::hardmaze {
namespace {

std::shared_ptr<const MazeMap> shipped_map() {
  static const auto map = std::make_shared<const MazeMap>(read_pbm(default_map_path()), kWorldSize);
  return map;
}

// Arguments: batch size (12: a SERENE emitter step, 200: an NS generation),
// threads. Every episode runs all 2000 steps.
void BM_HardmazeEpisodes(benchmark::State& state) {
  const GenomeMatrix genomes = bench::random_genomes(state.range(0), kNetwork.genome_size());
  HardmazeSettings settings;
  settings.threads = static_cast<int>(state.range(1));
  HardmazeEvaluator evaluator(shipped_map(), HardmazeTask{}, settings);
  Evaluations out;
  for (auto _ : state) evaluator.evaluate(genomes, out);
  state.counters["robot_steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * genomes.rows() * settings.episode_steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HardmazeEpisodes)
    ->ArgNames({"batch", "threads"})
    ->Args({12, 1})
    ->Args({12, 2})
    ->Args({200, 1})
    ->Args({200, 2})
    ->Args({2000, 1})
    ->Args({2000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Poses visited by random robots, so the kernels see realistic places.
std::vector<Pose> visited_poses() {
  const GenomeMatrix genomes = bench::random_genomes(64, kNetwork.genome_size());
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  MazeBatch robots(*shipped_map(), MazeScene(HardmazeTask{}), genomes.rows());
  std::vector<Pose> poses;
  double observation[kObservationSize], actions[2];
  for (int step = 0; step < kEpisodeSteps; ++step)
    for (std::size_t k = 0; k < robots.size(); ++k) {
      robots.observe(k, observation);
      controller.forward(genomes.row(k), observation, actions, scratch.data());
      robots.step(k, actions);
      if (step % 50 == 0) poses.push_back(robots.pose(k));
    }
  return poses;
}

void BM_HardmazeController(benchmark::State& state) {
  const GenomeMatrix genomes = bench::random_genomes(1, kNetwork.genome_size());
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  double observation[kObservationSize] = {40, 100, 25, 0, 1}, actions[2];
  for (auto _ : state) {
    controller.forward(genomes.row(0), observation, actions, scratch.data());
    benchmark::DoNotOptimize(actions);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HardmazeController);

void BM_HardmazeArcMove(benchmark::State& state) {
  const std::vector<Pose> poses = visited_poses();
  std::size_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arc_move(poses[n], 0.3f, 0.8f));
    n = (n + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HardmazeArcMove);

void BM_HardmazeCollision(benchmark::State& state) {
  const std::vector<Pose> poses = visited_poses();
  std::size_t n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(check_collision(*shipped_map(), poses[n].x, poses[n].y, poses[n].theta));
    n = (n + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HardmazeCollision);

// The three lasers of one step.
void BM_HardmazeLasers(benchmark::State& state) {
  const std::vector<Pose> poses = visited_poses();
  std::size_t n = 0;
  for (auto _ : state) {
    for (float angle : kLaserAngles)
      benchmark::DoNotOptimize(laser_distance(*shipped_map(), poses[n].x, poses[n].y, poses[n].theta, angle));
    n = (n + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HardmazeLasers);

}  // namespace
}  // namespace serene::hardmaze
