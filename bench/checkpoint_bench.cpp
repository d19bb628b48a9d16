// The cost of a checkpoint at the paper's budget: a journal of 500 000
// evaluations in NS-sized batches of 200, encoded and written atomically
// (with fsync) as a run does every --checkpoint-every evaluations; and read
// back, as --resume does once.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "engine/random.hpp"
#include "experiment/checkpoint/checkpoint_file.hpp"

namespace serene {
namespace {

Checkpoint checkpoint_of(long evaluations) {
  Checkpoint checkpoint;
  checkpoint.task = "hardmaze";
  checkpoint.algorithm = "serene";
  checkpoint.settings = R"({"budget":500000})";
  Random random(3);
  Evaluations batch;
  for (long done = 0; done < evaluations; done += 200) {
    batch.resize(200, 0);
    for (std::size_t i = 0; i < 200; ++i) {
      batch.bd[2 * i] = random.uniform();
      batch.bd[2 * i + 1] = random.uniform();
      batch.reward[i] = 0.0;
      batch.area[i] = -1;
    }
    checkpoint.journal.append(static_cast<std::uint64_t>(done), batch);
  }
  return checkpoint;
}

std::string scratch_path() {
  return (std::filesystem::temp_directory_path() / ("serene_bench_checkpoint_" + std::to_string(getpid()))).string();
}

void BM_CheckpointWrite(benchmark::State& state) {
  const Checkpoint checkpoint = checkpoint_of(state.range(0));
  const std::string path = scratch_path();
  for (auto _ : state) write_checkpoint(path, checkpoint);
  state.counters["MB"] = std::filesystem::file_size(path) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_CheckpointWrite)->Arg(500000)->Unit(benchmark::kMillisecond);

void BM_CheckpointRead(benchmark::State& state) {
  const std::string path = scratch_path();
  write_checkpoint(path, checkpoint_of(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(read_checkpoint(path, 2).journal.evaluations());
  std::filesystem::remove(path);
}
BENCHMARK(BM_CheckpointRead)->Arg(500000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace serene
