// How a batch is shared out over ranks: consecutive slices that cover it, as
// equal as possible, rank 0 first; and which batches are worth sending.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "experiment/mpi/batch_split.hpp"

namespace serene {
namespace {

TEST(BatchSplit, SlicesCoverTheBatchAsEquallyAsPossible) {
  for (int ranks : {1, 2, 3, 7})
    for (std::size_t rows : {0u, 1u, 5u, 12u, 200u, 201u}) {
      SCOPED_TRACE(std::to_string(rows) + " rows over " + std::to_string(ranks));
      const std::vector<std::size_t> slices = slice_rows(rows, ranks);
      ASSERT_EQ(slices.size(), static_cast<std::size_t>(ranks));
      EXPECT_EQ(std::accumulate(slices.begin(), slices.end(), std::size_t{0}), rows);
      for (std::size_t r = 1; r < slices.size(); ++r) {
        EXPECT_LE(slices[r], slices[r - 1]) << "the first ranks take the remainder";
        EXPECT_LE(slices[0] - slices[r], 1u);
      }
    }
  EXPECT_EQ(slice_rows(51, 2), (std::vector<std::size_t>{26, 25}));
  EXPECT_EQ(slice_rows(1, 3), (std::vector<std::size_t>{1, 0, 0}));
}

TEST(SpreadRule, SpreadsABatchWhoseTimeAloneReachesTheThreshold) {
  SpreadRule rule;
  EXPECT_TRUE(rule.worth_spreading(12)) << "nothing seen yet: spread";
  EXPECT_FALSE(rule.worth_spreading(1)) << "one genome cannot be shared";
  // 200 arms alone in 20 ms: 0.1 ms each.
  rule.observe(200, 1, 0.020);
  EXPECT_FALSE(rule.worth_spreading(12));  // 1.2 ms alone
  EXPECT_FALSE(rule.worth_spreading(99));  // 9.9 ms
  EXPECT_TRUE(rule.worth_spreading(101));  // 10.1 ms
  // A spread batch took its largest slice's time: 201 over 2 ranks is 101
  // genomes in 101 ms, 1 ms each.
  rule.observe(201, 2, 0.101);
  EXPECT_FALSE(rule.worth_spreading(9));
  EXPECT_TRUE(rule.worth_spreading(11));
}

TEST(SpreadRule, IgnoresEmptyOrNonsensicalObservations) {
  SpreadRule rule;
  rule.observe(200, 1, 0.020);
  rule.observe(0, 1, 5.0);
  rule.observe(10, 1, std::nan(""));
  rule.observe(10, 1, -1.0);
  EXPECT_FALSE(rule.worth_spreading(99));
  EXPECT_TRUE(rule.worth_spreading(101));
}

TEST(BatchSplit, NeedsARank) { EXPECT_THROW(slice_rows(10, 0), std::invalid_argument); }

}  // namespace
}  // namespace serene
