#include "algorithms/cvt_grid.hpp"

#include <limits>
#include <stdexcept>

#include "engine/random.hpp"

namespace serene {

namespace {

// The CVT's own seed, apart from the run's: the cells depend on the bounds
// and the number of centroids only.
constexpr std::uint64_t kCvtSeed = 20180925;

std::size_t nearest_centroid(const BdTree& tree, const double* bd) {
  std::size_t index = 0;
  double squared = 0;
  tree.nearest(bd, 1, &index, &squared);
  return index;
}

}  // namespace

std::vector<double> cvt_centroids(const ProblemInfo& problem, std::size_t count) {
  const std::size_t dims = problem.bd_dims();
  if (count < 1 || dims < 1 || problem.bd_upper.size() != dims)
    throw std::invalid_argument("a CVT needs at least one centroid and one lower and upper bound per BD dimension");
  const std::size_t samples = kCvtSamplesPerCentroid * count;
  Random random(kCvtSeed);
  std::vector<double> points(samples * dims);
  for (std::size_t s = 0; s < samples; ++s)
    for (std::size_t d = 0; d < dims; ++d)
      points[s * dims + d] = problem.bd_lower[d] + (problem.bd_upper[d] - problem.bd_lower[d]) * random.uniform();
  // The first samples start as the centroids: they are uniform draws already.
  std::vector<double> centroids(points.begin(), points.begin() + static_cast<long>(count * dims));
  std::vector<std::size_t> owner(samples, std::numeric_limits<std::size_t>::max());
  std::vector<double> sums(count * dims);
  std::vector<std::size_t> members(count);
  for (int iteration = 0; iteration < kCvtIterations; ++iteration) {
    const std::unique_ptr<const BdTree> tree = make_bd_tree(centroids.data(), count, dims);
    bool moved = false;
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(members.begin(), members.end(), 0);
    for (std::size_t s = 0; s < samples; ++s) {
      const double* point = &points[s * dims];
      const std::size_t c = nearest_centroid(*tree, point);
      moved |= c != owner[s];
      owner[s] = c;
      ++members[c];
      for (std::size_t d = 0; d < dims; ++d) sums[c * dims + d] += point[d];
    }
    if (!moved) break;
    // A centroid that no sample is nearest to stays where it is.
    for (std::size_t c = 0; c < count; ++c)
      if (members[c] > 0)
        for (std::size_t d = 0; d < dims; ++d)
          centroids[c * dims + d] = sums[c * dims + d] / static_cast<double>(members[c]);
  }
  return centroids;
}

CvtGrid::CvtGrid(const ProblemInfo& problem, std::size_t centroids)
    : count_(centroids),
      centroids_(cvt_centroids(problem, centroids)),
      tree_(make_bd_tree(centroids_.data(), count_, problem.bd_dims())) {}

std::size_t CvtGrid::cell_of(const double* bd) const { return nearest_centroid(*tree_, bd); }

}  // namespace serene
