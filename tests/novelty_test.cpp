#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/novelty.hpp"
#include "engine/random.hpp"

namespace serene {
namespace {

TEST(Novelty, HandComputedOnALine) {
  const std::vector<double> bds{0, 0, 1, 0, 2, 0, 3, 0};
  const NoveltyIndex index(bds.data(), 4, 2, 2);
  EXPECT_DOUBLE_EQ(index.of_member(0), 1.5);  // neighbours 1 and 2
  EXPECT_DOUBLE_EQ(index.of_member(1), 1.0);  // 0 and 2
  const double far[2] = {10, 0};
  EXPECT_DOUBLE_EQ(index.of_point(far), 7.5);  // 3 and 2
}

TEST(Novelty, ExcludesAMemberByIdentityNotTheNearestNeighbour) {
  // An outside query at a member's position keeps that zero distance: the
  // released code dropped the nearest neighbour of every query.
  const std::vector<double> bds{0, 0, 1, 0, 2, 0};
  const NoveltyIndex index(bds.data(), 3, 2, 2);
  const double at_first[2] = {0, 0};
  EXPECT_DOUBLE_EQ(index.of_member(0), 1.5);
  EXPECT_DOUBLE_EQ(index.of_point(at_first), 0.5);
  EXPECT_DOUBLE_EQ(brute_force_novelty_of_point(bds.data(), 3, 2, at_first, 2), 0.5);
}

TEST(Novelty, AveragesOverFewerThanKNeighbours) {
  const std::vector<double> bds{0, 0, 3, 4, 0, 1};
  const NoveltyIndex index(bds.data(), 3, 2);
  EXPECT_DOUBLE_EQ(index.of_member(0), (5.0 + 1.0) / 2);
  const std::vector<double> single{0.5, 0.5};
  EXPECT_EQ(NoveltyIndex(single.data(), 1, 2).of_member(0), 0.0);
}

TEST(Novelty, DuplicatesCountAsNeighboursAtDistanceZero) {
  const std::vector<double> bds{1, 1, 1, 1, 1, 1, 4, 5};
  const NoveltyIndex index(bds.data(), 4, 2, 3);
  EXPECT_DOUBLE_EQ(index.of_member(0), 5.0 / 3);  // 0, 0, 5
  EXPECT_DOUBLE_EQ(index.of_member(3), 5.0);
}

TEST(Novelty, KdTreeEqualsBruteForceBitForBit) {
  Random random(2024);
  for (std::size_t count : {1u, 2u, 15u, 16u, 17u, 300u, 2000u}) {
    std::vector<double> bds(2 * count);
    for (double& v : bds) v = random.uniform();
    // Duplicates and points on a coarse lattice make ties.
    for (std::size_t i = 0; i + 1 < count; i += 7) {
      bds[2 * (i + 1)] = bds[2 * i];
      bds[2 * (i + 1) + 1] = bds[2 * i + 1];
    }
    for (std::size_t i = 3; i < count; i += 5) {
      bds[2 * i] = std::floor(bds[2 * i] * 10) / 10;
      bds[2 * i + 1] = std::floor(bds[2 * i + 1] * 10) / 10;
    }
    const NoveltyIndex index(bds.data(), count, 2);
    for (std::size_t i = 0; i < count; ++i)
      ASSERT_EQ(index.of_member(i), brute_force_novelty_of_member(bds.data(), count, 2, i))
          << "member " << i << " of " << count;
    for (int q = 0; q < 50; ++q) {
      const double point[2] = {random.uniform() * 1.2 - 0.1, random.uniform()};
      ASSERT_EQ(index.of_point(point), brute_force_novelty_of_point(bds.data(), count, 2, point));
    }
  }
}

}  // namespace
}  // namespace serene
