#pragma once
// A KD-tree (nanoflann) over a contiguous N x dims buffer of BDs, which must
// outlive it: the nearest members of a point, nearest first. Novelty and the
// CVT archive's cells both look up neighbours through it. A 2-D tree has its
// dimension fixed at compile time, as fast as a fixed-size tree goes.
#include <cstddef>
#include <memory>

namespace serene {

class BdTree {
 public:
  virtual ~BdTree() = default;
  // The `wanted` nearest, nearest first, their indices and squared distances;
  // returns how many were found.
  virtual std::size_t nearest(const double* bd, std::size_t wanted, std::size_t* indices, double* squared) const = 0;
};

// Throws std::invalid_argument for dims < 1.
std::unique_ptr<const BdTree> make_bd_tree(const double* bds, std::size_t count, std::size_t dims);

}  // namespace serene
