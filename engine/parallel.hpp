#pragma once
// Splits a batch across OpenMP threads. Each tile of consecutive individuals
// is owned by one thread for the whole call, so per-individual results never
// depend on the thread count.
#include <cstddef>
#include <functional>

namespace serene {

// Number of cores OpenMP sees: the default for --threads.
int available_cores();

// Calls work(begin, end) for consecutive tiles [begin, end) of at most
// tile_size individuals covering [0, count), on up to `threads` threads.
void parallel_for_tiles(std::size_t count, std::size_t tile_size, int threads,
                        const std::function<void(std::size_t, std::size_t)>& work);

// The tile size for a batch of `count` on `threads` threads, at most
// max_tile: a batch of at most one tile a thread is split evenly, so that an
// emitter step of 12 on 2 threads runs as 6 + 6, not 8 + 4 (the slower thread
// sets the time). Larger batches keep max_tile.
std::size_t even_tile_size(std::size_t count, std::size_t max_tile, int threads);

// Inside work(): the thread running it, 0 to threads - 1.
int tile_thread();

}  // namespace serene
