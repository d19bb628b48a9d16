#pragma once
// Novelty (docs/spec.md §3): mean Euclidean distance from a BD to its k nearest
// neighbours in a reference set. A query that is itself a member of the set
// is excluded by identity; with fewer than k others, the mean is over what
// exists (0 with none). Distances are summed in ascending order, so the
// KD-tree and the brute-force versions agree bit for bit.
#include <cstddef>
#include <memory>
#include <vector>

namespace serene {

constexpr int kNoveltyNeighbours = 15;

class BdTree;

// Over a contiguous N x dims BD buffer, which must outlive it, through a
// KD-tree (bd_tree.hpp).
class NoveltyIndex {
 public:
  NoveltyIndex(const double* bds, std::size_t count, std::size_t dims, int k = kNoveltyNeighbours);
  ~NoveltyIndex();
  NoveltyIndex(const NoveltyIndex&) = delete;
  NoveltyIndex& operator=(const NoveltyIndex&) = delete;

  // Novelty of reference point `member`, itself excluded.
  double of_member(std::size_t member) const;
  // Novelty of a point that is not in the reference set.
  double of_point(const double* bd) const;
  // The released code's rule for such a point: its nearest neighbour is
  // dropped as if it were the point itself.
  double of_point_dropping_nearest(const double* bd) const;

 private:
  // exclude: a member's index, kDropNearest, or kExcludeNone.
  double query(const double* bd, long exclude) const;
  static constexpr long kExcludeNone = -1;
  static constexpr long kDropNearest = -2;
  std::unique_ptr<const BdTree> tree_;
  const double* bds_ = nullptr;
  std::size_t count_;
  std::size_t dims_;
  int k_;
};

// The same definitions by exhaustive search: the tests' ground truth.
double brute_force_novelty_of_member(const double* bds, std::size_t count, std::size_t dims, std::size_t member,
                                     int k = kNoveltyNeighbours);
double brute_force_novelty_of_point(const double* bds, std::size_t count, std::size_t dims, const double* bd,
                                    int k = kNoveltyNeighbours);
double brute_force_novelty_of_point_dropping_nearest(const double* bds, std::size_t count, std::size_t dims,
                                                     const double* bd, int k = kNoveltyNeighbours);

// Mean of the square roots of the first `count` ascending squared distances.
double mean_distance(const double* sorted_squared, std::size_t count);

}  // namespace serene
