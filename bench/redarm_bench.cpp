// Redundant-arm throughput: whole episodes of a batch, and the kernels alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "bench/random_genomes.hpp"
#include "tasks/redarm/arm_batch.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene::redarm {
namespace {

// Arguments: batch size, threads. Counter env_steps/s counts the control
// steps actually simulated (an arm that stops early simulates fewer).
void BM_RedarmEpisodes(benchmark::State& state) {
  const GenomeMatrix genomes = bench::random_genomes(state.range(0), kNetwork.genome_size());
  RedarmSettings settings;
  settings.threads = static_cast<int>(state.range(1));
  RedarmEvaluator evaluator(settings);
  Evaluations out;
  double steps = 0;
  for (auto _ : state) {
    evaluator.evaluate(genomes, out);
    for (double stop : out.final_state) steps += stop < 0 ? settings.episode_steps : stop;
  }
  state.counters["env_steps/s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * genomes.rows()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RedarmEpisodes)
    ->ArgNames({"batch", "threads"})
    ->Args({200, 1})
    ->Args({200, 2})
    ->Args({2000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_RedarmController(benchmark::State& state) {
  const GenomeMatrix genomes = bench::random_genomes(1, kNetwork.genome_size());
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  double observation[kJoints], actions[kJoints];
  std::fill(observation, observation + kJoints, 0.3);
  for (auto _ : state) {
    controller.forward(genomes.row(0), observation, actions, scratch.data());
    benchmark::DoNotOptimize(actions);
    observation[0] = actions[0];
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RedarmController);

// Two sub-steps of geometry and legality, the simulator's share of a step.
void BM_RedarmPhysicsStep(benchmark::State& state) {
  ArmBatch arms(1);
  double actions[kJoints];
  for (int j = 0; j < kJoints; ++j) actions[j] = (j % 2 ? 0.5 : -0.4);
  int step = 0;
  for (auto _ : state) {
    if (!arms.running(0) || step == 100) {
      arms.reset();
      step = 0;
    }
    arms.step(0, actions);
    ++step;
    benchmark::DoNotOptimize(arms.end_x(0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RedarmPhysicsStep);

}  // namespace
}  // namespace serene::redarm
