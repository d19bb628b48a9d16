// Ant-maze throughput: the batched evaluator, on MuJoCo or on the SoA
// backend, against a bare loop of mj_step that replays the same controls, on
// the shipped model (the difference is what the batching, the observations
// and the controller cost) or on the original's geometry, every wall a box
// (what the border planes gain; the SoA backend's speed goal is taken
// against it). And the physics alone, a fixed number of control steps, for
// callgrind's instruction counts (bench/README.md, "Ant maze").
#include <benchmark/benchmark.h>
#include <omp.h>

#include <ctime>
#include <functional>
#include <memory>
#include <vector>

#include "algorithms/genome_ops.hpp"
#include "engine/parallel.hpp"
#include "engine/random.hpp"
#include "tasks/antmaze/antmaze_evaluator.hpp"
#include "tasks/antmaze/soa_ant_batch.hpp"

namespace serene::antmaze {
namespace {

// Short episodes: the ant's cost per control step hardly depends on the
// episode's length; evaluations/s is scaled to full 3000-step episodes. The
// SoA backend's goal is timed on full episodes too (docs/tasks/antmaze.md, "Speed").
constexpr int kBenchSteps = 300;
constexpr std::uint64_t kSeed = 1;

std::shared_ptr<const AntModel> shipped_model() {
  static const auto model = std::make_shared<const AntModel>(default_model_path());
  return model;
}

std::shared_ptr<const AntModel> box_walls_model() {
  static const auto model = std::make_shared<const AntModel>(box_walls_model_path());
  return model;
}

GenomeMatrix random_genomes(std::size_t count) {
  Random random(1);
  GenomeMatrix genomes(count, kNetwork.genome_size());
  for (std::size_t i = 0; i < count; ++i) sample_genome(random, genomes.row(i), genomes.genome_size());
  return genomes;
}

// The controls each genome's episode sends, recorded once.
std::vector<std::vector<double>> recorded_controls(const GenomeMatrix& genomes, const ResetNoise& noise, int steps) {
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  AntSimulator ant(*shipped_model());
  std::vector<std::vector<double>> controls(genomes.rows());
  double observation[kObservationSize], actions[kMotors];
  for (std::size_t i = 0; i < genomes.rows(); ++i) {
    ant.reset(&noise);
    for (int step = 0; step < steps; ++step) {
      ant.observe(observation);
      controller.forward(genomes.row(i), observation, actions, scratch.data());
      ant.step(actions);
      controls[i].insert(controls[i].end(), actions, actions + kMotors);
    }
  }
  return controls;
}

// The same episodes with nothing but MuJoCo, split across threads the same
// way: mj_resetData, noise, mj_forward, then per control step the recorded
// ctrl and 5 mj_step. Returns each episode's final torso x.
class BareMjStepLoop {
 public:
  BareMjStepLoop(const mjModel* model, const GenomeMatrix& genomes, int threads, int steps)
      : model_(model),
        threads_(threads),
        steps_(steps),
        noise_(draw_reset_noise(kSeed)),
        controls_(recorded_controls(genomes, noise_, steps)) {
    for (int t = 0; t < threads; ++t) data_.push_back(mj_makeData(model_));
  }
  ~BareMjStepLoop() {
    for (mjData* d : data_) mj_deleteData(d);
  }

  std::vector<double> run() {
    std::vector<double> final_x(controls_.size());
    parallel_for_tiles(controls_.size(), 1, threads_, [&](std::size_t begin, std::size_t end) {
      mjData* d = data_[omp_get_thread_num()];
      for (std::size_t i = begin; i < end; ++i) {
        mj_resetData(model_, d);
        for (int q = 0; q < kPositions; ++q) d->qpos[q] += noise_.qpos[q];
        for (int v = 0; v < kVelocities; ++v) d->qvel[v] += noise_.qvel[v];
        mj_forward(model_, d);
        const double* ctrl = controls_[i].data();
        for (int step = 0; step < steps_; ++step, ctrl += kMotors) {
          for (int a = 0; a < kMotors; ++a) d->ctrl[a] = ctrl[a];
          for (int k = 0; k < kFrameSkip; ++k) mj_step(model_, d);
        }
        final_x[i] = d->qpos[0];
      }
    });
    return final_x;
  }

 private:
  const mjModel* model_;
  int threads_;
  int steps_;
  ResetNoise noise_;
  std::vector<std::vector<double>> controls_;
  std::vector<mjData*> data_;
};

// CPU seconds of the whole process (all threads): on a loaded machine the
// wall clock measures the other processes too.
double cpu_seconds_of(const std::function<void()>& work) {
  const std::clock_t start = std::clock();
  work();
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// Arguments: batch size, threads, the bare loop's model (0: the shipped one,
// 1: the original's box walls), the evaluator's backend (0: MuJoCo, 1: SoA),
// control steps an episode.
// Each iteration runs the batch through the evaluator, then the same
// episodes through the bare loop, so that both see the same machine load;
// batched/bare is the evaluator's speed over the bare loop's (on MuJoCo, 1 =
// no overhead).
void BM_AntmazeEpisodesVsBareMjStep(benchmark::State& state) {
  const GenomeMatrix genomes = random_genomes(state.range(0));
  AntmazeSettings settings;
  const int steps = static_cast<int>(state.range(4));
  settings.episode_steps = steps;
  settings.threads = static_cast<int>(state.range(1));
  settings.seed = kSeed;
  settings.backend = state.range(3) == 1 ? Backend::soa : Backend::mujoco;
  AntmazeEvaluator evaluator(shipped_model(), settings);
  const mjModel* bare_model = (state.range(2) == 0 ? shipped_model() : box_walls_model())->compiled();
  BareMjStepLoop bare(bare_model, genomes, settings.threads, steps);
  Evaluations out;
  std::vector<double> bare_x;
  double batched_seconds = 0, bare_seconds = 0;
  for (auto _ : state) {
    batched_seconds += cpu_seconds_of([&] { evaluator.evaluate(genomes, out); });
    bare_seconds += cpu_seconds_of([&] { bare_x = bare.run(); });
  }
  // No ant reaches a wall in 300 steps, so on MuJoCo both models give the
  // same doubles (the SoA backend's episodes part from MuJoCo's by chaos).
  for (std::size_t i = 0; settings.backend == Backend::mujoco && i < genomes.rows(); ++i)
    if (out.final_state[2 * i] != bare_x[i]) state.SkipWithError("the bare loop did not replay the episodes");
  const double control_steps = static_cast<double>(state.iterations() * genomes.rows() * steps);
  // Rates per CPU second.
  state.counters["batched_steps/s"] = control_steps / batched_seconds;
  state.counters["bare_steps/s"] = control_steps / bare_seconds;
  state.counters["batched/bare"] = bare_seconds / batched_seconds;
  state.counters["evaluations/s"] = control_steps / kEpisodeSteps / batched_seconds;  // of 3000 steps
}
BENCHMARK(BM_AntmazeEpisodesVsBareMjStep)
    ->ArgNames({"batch", "threads", "bare_on_boxes", "soa", "steps"})
    ->Args({4, 1, 0, 0, kBenchSteps})
    ->Args({4, 2, 0, 0, kBenchSteps})
    ->Args({4, 1, 1, 0, kBenchSteps})
    ->Args({4, 2, 1, 0, kBenchSteps})
    ->Args({8, 1, 1, 1, kBenchSteps})
    ->Args({8, 2, 1, 1, kBenchSteps})
    ->Args({8, 1, 1, 1, kEpisodeSteps})  // the SoA backend's goal: 8 genomes, full episodes, 1 thread
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The physics alone for callgrind: 300 control steps (1 500 physics steps)
// of `ants` ants under their recorded controls, on the SoA backend (stepped
// together, as a tile is) or by mj_step on the original's box walls (one
// after another), `episodes` times in one iteration: the instruction counts
// of the runs with 2 and 1 episodes differ by what 1 500 physics steps of
// the ants cost, the set-up cancelling out.
void BM_AntmazePhysicsAlone(benchmark::State& state) {
  const bool soa_backend = state.range(0) == 1;
  const std::size_t ants = static_cast<std::size_t>(state.range(1));
  const GenomeMatrix genomes = random_genomes(ants);
  const ResetNoise noise = draw_reset_noise(kSeed);
  const std::vector<std::vector<double>> controls = recorded_controls(genomes, noise, kBenchSteps);
  auto soa_model = std::make_shared<const soa::SoaAntModel>(*shipped_model()->compiled());
  soa::SoaAntBatch batch(soa_model, ants, &noise, kFrameSkip);
  std::vector<std::size_t> ids(ants);
  for (std::size_t i = 0; i < ants; ++i) ids[i] = i;
  std::vector<double> step_controls(ants * kMotors);
  const mjModel* boxes = box_walls_model()->compiled();
  mjData* d = mj_makeData(boxes);
  const auto soa_episode = [&] {
    batch.reset();
    for (int step = 0; step < kBenchSteps; ++step) {
      for (std::size_t i = 0; i < ants; ++i)
        std::copy_n(&controls[i][step * kMotors], kMotors, &step_controls[i * kMotors]);
      batch.step_together(ids.data(), ants, step_controls.data());
    }
    benchmark::DoNotOptimize(batch.torso_x(0));
  };
  const auto mujoco_episode = [&](std::size_t ant) {
    const double* ctrl = controls[ant].data();
    mj_resetData(boxes, d);
    for (int q = 0; q < kPositions; ++q) d->qpos[q] += noise.qpos[q];
    for (int v = 0; v < kVelocities; ++v) d->qvel[v] += noise.qvel[v];
    mj_forward(boxes, d);
    for (int step = 0; step < kBenchSteps; ++step, ctrl += kMotors) {
      for (int a = 0; a < kMotors; ++a) d->ctrl[a] = ctrl[a];
      for (int k = 0; k < kFrameSkip; ++k) mj_step(boxes, d);
    }
    benchmark::DoNotOptimize(d->qpos[0]);
  };
  for (auto _ : state)
    for (int episode = 0; episode < state.range(2); ++episode) {
      if (soa_backend) {
        soa_episode();
      } else {
        for (std::size_t ant = 0; ant < ants; ++ant) mujoco_episode(ant);
      }
    }
  mj_deleteData(d);
  state.counters["physics_steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(2) * state.range(1)) * kBenchSteps * kFrameSkip,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AntmazePhysicsAlone)
    ->ArgNames({"soa", "ants", "episodes"})
    ->ArgsProduct({{0, 1}, {1, 4}, {1, 2}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// One forward pass of the 29-10-10-10-8 network: once per control step.
void BM_AntmazeController(benchmark::State& state) {
  const GenomeMatrix genomes = random_genomes(1);
  const Controller controller(kNetwork);
  std::vector<double> scratch(controller.scratch_size());
  double observation[kObservationSize] = {}, actions[kMotors];
  observation[2] = 0.6;
  observation[3] = 1;
  for (auto _ : state) {
    controller.forward(genomes.row(0), observation, actions, scratch.data());
    benchmark::DoNotOptimize(actions);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AntmazeController);

}  // namespace
}  // namespace serene::antmaze
