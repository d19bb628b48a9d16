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

// Inside work(): the thread running it, 0 to threads - 1.
int tile_thread();

}  // namespace serene
