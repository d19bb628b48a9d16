#include "engine/parallel.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>

namespace serene {

namespace {

// The process whose OpenMP teams run on several threads: the first to start
// one. libgomp keeps its thread pool across fork() but not the pool's
// threads, so a team in a child (Python's multiprocessing, say) would wait
// for them for ever; there the calling thread runs every tile itself, which
// gives the same results (see parallel.hpp).
std::atomic<pid_t> team_process{0};

int team_size_in_this_process(int team) {
  if (team == 1) return 1;
  pid_t first = 0;
  const pid_t self = getpid();
  return team_process.compare_exchange_strong(first, self) || first == self ? team : 1;
}

}  // namespace

int available_cores() { return std::max(1, omp_get_num_procs()); }

void parallel_for_tiles(std::size_t count, std::size_t tile_size, int threads,
                        const std::function<void(std::size_t, std::size_t)>& work) {
  if (tile_size == 0) throw std::invalid_argument("tile size must be positive");
  const long tiles = static_cast<long>((count + tile_size - 1) / tile_size);
  const int team =
      team_size_in_this_process(static_cast<int>(std::max(1L, std::min<long>(std::max(threads, 1), tiles))));
  // An exception may not leave an OpenMP region: keep the first, rethrow after.
  std::exception_ptr failure;
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (long t = 0; t < tiles; ++t) {
    const std::size_t begin = static_cast<std::size_t>(t) * tile_size;
    try {
      work(begin, std::min(count, begin + tile_size));
    } catch (...) {
#pragma omp critical(serene_parallel_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

std::size_t even_tile_size(std::size_t count, std::size_t max_tile, int threads) {
  const std::size_t team = static_cast<std::size_t>(std::max(threads, 1));
  if (count == 0 || count > team * max_tile) return max_tile;
  return (count + team - 1) / team;
}

int tile_thread() { return omp_get_thread_num(); }

}  // namespace serene
