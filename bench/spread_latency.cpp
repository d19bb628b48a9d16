// serene_spread_latency: the time one batch takes through the MPI spread
// (built with MPI only). Launch it like a task binary, under mpirun; rank 0
// times `--batches` batches of `--batch` random genomes, either spread over
// every rank or evaluated by rank 0 alone, and prints one line. It measures
// what kMinSpreadSeconds (experiment/mpi/batch_split.hpp) is chosen from;
// scripts/bench-spread.sh runs the whole grid (bench/README.md, "MPI: batch latency of the spread").
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "bench/random_genomes.hpp"
#include "experiment/mpi/rank_world.hpp"
#include "experiment/run/version.hpp"
#include "tasks/hardmaze/hardmaze_evaluator.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"
#ifdef SERENE_BENCH_ANTMAZE
#include "tasks/antmaze/antmaze_evaluator.hpp"
#endif

namespace serene {
namespace {

// episode_steps 0: the task's own.
std::unique_ptr<BatchEvaluator> make_evaluator(const std::string& task, int threads, int episode_steps) {
  if (task == "redarm") {
    redarm::RedarmSettings settings;
    settings.threads = threads;
    if (episode_steps > 0) settings.episode_steps = episode_steps;
    return std::make_unique<redarm::RedarmEvaluator>(settings);
  }
  if (task == "hardmaze") {
    hardmaze::HardmazeSettings settings;
    settings.threads = threads;
    if (episode_steps > 0) settings.episode_steps = episode_steps;
    auto map = std::make_shared<const hardmaze::MazeMap>(hardmaze::read_pbm(hardmaze::default_map_path()),
                                                         hardmaze::kWorldSize);
    return std::make_unique<hardmaze::HardmazeEvaluator>(map, hardmaze::HardmazeTask{}, settings);
  }
#ifdef SERENE_BENCH_ANTMAZE
  if (task == "antmaze") {
    antmaze::AntmazeSettings settings;
    settings.threads = threads;
    if (episode_steps > 0) settings.episode_steps = episode_steps;
    auto model = std::make_shared<const antmaze::AntModel>(antmaze::default_model_path());
    return std::make_unique<antmaze::AntmazeEvaluator>(model, settings);
  }
#endif
  throw std::invalid_argument("unknown task " + task);
}

int run(int argc, char** argv) {
  RankWorld world(argc, argv);
  std::string task = "hardmaze";
  std::size_t batch = 12;
  int batches = 20;
  int threads = world.threads_per_rank();
  int episode_steps = 0;
  bool spread = true;
  CLI::App app{"serene_spread_latency: seconds per batch, spread over the MPI ranks or on rank 0 alone"};
  app.add_option("--task", task, "redarm, hardmaze or antmaze")->capture_default_str();
  app.add_option("--batch", batch, "Genomes per batch")->capture_default_str();
  app.add_option("--batches", batches, "Timed batches (after one untimed)")->capture_default_str();
  app.add_option("--threads", threads, "Threads per rank")->capture_default_str();
  app.add_option("--episode-steps", episode_steps, "Steps of an episode (0: the task's; 1: the protocol's own cost)")
      ->capture_default_str();
  app.add_option("--spread", spread, "1: spread every batch over the ranks, 0: rank 0 alone")->capture_default_str();
  app.set_version_flag("--version", version_line("serene_spread_latency"), "Print the version (and the build's git commit) and exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForVersion& version) {
    if (world.is_root()) std::printf("%s\n", version.what());
    return 0;
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }

  const std::unique_ptr<BatchEvaluator> local = make_evaluator(task, threads, episode_steps);
  if (!world.is_root()) {
    world.serve(local.get(), "");
    return 0;
  }
  const std::unique_ptr<BatchEvaluator> spread_evaluator =
      world.spread(*local, spread ? SpreadMode::always : SpreadMode::never);
  BatchEvaluator& evaluator = spread_evaluator ? *spread_evaluator : *local;
  const GenomeMatrix genomes = bench::random_genomes(batch, evaluator.problem().genome_size);
  Evaluations out;
  evaluator.evaluate(genomes, out);  // untimed: first-touch allocations
  const auto start = std::chrono::steady_clock::now();
  for (int b = 0; b < batches; ++b) evaluator.evaluate(genomes, out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / batches;
  world.stop_workers();
  std::printf("task=%s ranks=%d threads=%d batch=%zu episode_steps=%d spread=%d ms_per_batch=%.3f evals_per_s=%.1f\n",
              task.c_str(), world.size(), threads, batch, episode_steps, spread ? 1 : 0, 1e3 * seconds,
              batch / seconds);
  return 0;
}

}  // namespace
}  // namespace serene

int main(int argc, char** argv) { return serene::run(argc, argv); }
