#include "engine/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace serene {

int available_cores() { return std::max(1, omp_get_num_procs()); }

void parallel_for_tiles(std::size_t count, std::size_t tile_size, int threads,
                        const std::function<void(std::size_t, std::size_t)>& work) {
  if (tile_size == 0) throw std::invalid_argument("tile size must be positive");
  const long tiles = static_cast<long>((count + tile_size - 1) / tile_size);
  const int team = static_cast<int>(std::max(1L, std::min<long>(std::max(threads, 1), tiles)));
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
