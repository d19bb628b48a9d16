#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "engine/parallel.hpp"

namespace serene {
namespace {

TEST(ParallelForTiles, CoversEveryIndexExactlyOnce) {
  for (std::size_t count : {0u, 1u, 7u, 8u, 9u, 1000u}) {
    for (int threads : {1, 2, 3}) {
      std::vector<int> visits(count, 0);
      parallel_for_tiles(count, 8, threads, [&](std::size_t begin, std::size_t end) {
        EXPECT_LE(end - begin, 8u);
        for (std::size_t i = begin; i < end; ++i) ++visits[i];
      });
      for (int v : visits) EXPECT_EQ(v, 1);
    }
  }
}

TEST(EvenTileSize, SplitsABatchOfAtMostOneTileAThreadEvenly) {
  EXPECT_EQ(even_tile_size(12, 8, 2), 6u);  // an emitter step: 6 + 6
  EXPECT_EQ(even_tile_size(13, 8, 2), 7u);  // 7 + 6
  EXPECT_EQ(even_tile_size(16, 8, 2), 8u);
  EXPECT_EQ(even_tile_size(17, 8, 2), 8u);  // more than a tile a thread: unchanged
  EXPECT_EQ(even_tile_size(66, 8, 2), 8u);
  EXPECT_EQ(even_tile_size(12, 8, 1), 8u);  // one thread: lockstep as wide as allowed
  EXPECT_EQ(even_tile_size(5, 8, 3), 2u);   // 2 + 2 + 1
  EXPECT_EQ(even_tile_size(7, 1, 2), 1u);
  EXPECT_EQ(even_tile_size(0, 8, 2), 8u);
  // No tile exceeds the bound; a batch of at most one tile a thread gets at
  // most one tile a thread, of the fewest individuals that allows (the
  // slowest thread's share, ceil(count / threads), the least any split gives).
  for (std::size_t count = 1; count <= 40; ++count)
    for (int threads = 1; threads <= 4; ++threads) {
      const std::size_t tile = even_tile_size(count, 8, threads), team = static_cast<std::size_t>(threads);
      ASSERT_GE(tile, 1u);
      ASSERT_LE(tile, 8u);
      if (count > 8 * team) continue;
      ASSERT_LE((count + tile - 1) / tile, team) << count << " on " << threads;
      ASSERT_LT((tile - 1) * team, count) << count << " on " << threads;
    }
}

TEST(ParallelForTiles, RethrowsAnExceptionFromAThread) {
  EXPECT_THROW(parallel_for_tiles(100, 4, 2,
                                  [](std::size_t begin, std::size_t) {
                                    if (begin == 40) throw std::runtime_error("boom");
                                  }),
               std::runtime_error);
}

}  // namespace
}  // namespace serene
