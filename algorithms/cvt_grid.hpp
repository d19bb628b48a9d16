#pragma once
// The cells of a centroidal Voronoi tessellation of the BD bounds
// (CVT-MAP-Elites, Vassiliades, Chatzilygeroudis & Mouret 2018; docs/spec.md
// §4): a BD's cell is its nearest centroid. The centroids are Lloyd's k-means
// over uniform samples of the bounds drawn from a fixed seed, so every run
// over the same bounds with the same number of centroids has the same cells,
// whatever its own seed: runs of a campaign share them.
#include <cstddef>
#include <memory>
#include <vector>

#include "algorithms/archive_grid.hpp"
#include "algorithms/bd_tree.hpp"

namespace serene {

// Uniform samples per centroid, and Lloyd's iterations at most (it stops
// earlier once no sample changes its centroid).
constexpr std::size_t kCvtSamplesPerCentroid = 50;
constexpr int kCvtIterations = 50;

// `count` centroids over `problem`'s BD bounds, row-major (count x bd_dims).
std::vector<double> cvt_centroids(const ProblemInfo& problem, std::size_t count);

class CvtGrid final : public ArchiveGrid {
 public:
  CvtGrid(const ProblemInfo& problem, std::size_t centroids);
  std::size_t cell_count() const override { return count_; }
  std::size_t cell_of(const double* bd) const override;
  // Row `cell` is its centroid.
  const std::vector<double>& centroids() const { return centroids_; }

 private:
  std::size_t count_;
  std::vector<double> centroids_;
  std::unique_ptr<const BdTree> tree_;
};

}  // namespace serene
