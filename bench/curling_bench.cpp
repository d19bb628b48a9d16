// Curling throughput of each physics backend, whole episodes of a batch.
#include <benchmark/benchmark.h>

#include "bench/random_genomes.hpp"
#include "tasks/curling/curling_evaluator.hpp"

namespace serene::curling {
namespace {

// A batch of 200 random N(0, 1) genomes, 500 steps each, on one backend.
void run_episodes(benchmark::State& state, Backend backend) {
  const GenomeMatrix genomes = bench::random_genomes(200, kNetwork.genome_size());
  CurlingSettings settings;
  settings.backend = backend;
  settings.threads = static_cast<int>(state.range(0));
  CurlingEvaluator evaluator(settings);
  Evaluations out;
  for (auto _ : state) evaluator.evaluate(genomes, out);
  state.counters["episodes/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * genomes.rows()), benchmark::Counter::kIsRate);
}

// Arguments: threads. Both backends run in the same process, so the ratio of
// their episodes/s is taken under the same machine load.
void BM_CurlingBox2dEpisodes(benchmark::State& state) { run_episodes(state, Backend::box2d); }
void BM_CurlingSoaEpisodes(benchmark::State& state) { run_episodes(state, Backend::soa); }
BENCHMARK(BM_CurlingSoaEpisodes)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CurlingBox2dEpisodes)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace serene::curling
