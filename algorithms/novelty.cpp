#include "algorithms/novelty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "algorithms/bd_tree.hpp"

namespace serene {

namespace {

// Same arithmetic as nanoflann's L2_Simple_Adaptor: 0 + d0*d0 + d1*d1 + ...
double squared_distance(const double* a, const double* b, std::size_t dims) {
  double result = 0.0;
  for (std::size_t d = 0; d < dims; ++d) {
    const double diff = a[d] - b[d];
    result += diff * diff;
  }
  return result;
}

// Mean distance to the k nearest after leaving out `exclude` (-1: none) and
// then the `skip` nearest of the rest.
double brute_force(const double* bds, std::size_t count, std::size_t dims, const double* bd, long exclude, int k,
                   std::size_t skip = 0) {
  std::vector<double> squared;
  squared.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    if (static_cast<long>(i) != exclude) squared.push_back(squared_distance(bd, bds + dims * i, dims));
  const std::size_t used = std::min<std::size_t>(k + skip, squared.size());
  std::partial_sort(squared.begin(), squared.begin() + used, squared.end());
  return used <= skip ? 0.0 : mean_distance(squared.data() + skip, used - skip);
}

std::unique_ptr<const BdTree> make_novelty_tree(const double* bds, std::size_t count, std::size_t dims) {
  if (dims < 1) throw std::invalid_argument("novelty needs BDs of at least one dimension");
  return make_bd_tree(bds, count, dims);
}

}  // namespace

double mean_distance(const double* sorted_squared, std::size_t count) {
  if (count == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) sum += std::sqrt(sorted_squared[i]);
  return sum / static_cast<double>(count);
}

NoveltyIndex::NoveltyIndex(const double* bds, std::size_t count, std::size_t dims, int k)
    : tree_(make_novelty_tree(bds, count, dims)), bds_(bds), count_(count), dims_(dims), k_(k) {
  if (k < 1) throw std::invalid_argument("novelty needs k >= 1");
}

NoveltyIndex::~NoveltyIndex() = default;

double NoveltyIndex::of_member(std::size_t member) const {
  return query(bds_ + dims_ * member, static_cast<long>(member));
}

double NoveltyIndex::of_point(const double* bd) const { return query(bd, kExcludeNone); }

double NoveltyIndex::of_point_dropping_nearest(const double* bd) const { return query(bd, kDropNearest); }

double NoveltyIndex::query(const double* bd, long exclude) const {
  if (count_ == 0) return 0.0;
  // One more neighbour than needed, so one can be dropped.
  const bool drops_one = exclude != kExcludeNone;
  const std::size_t wanted = std::min<std::size_t>(k_ + (drops_one ? 1 : 0), count_);
  std::vector<std::size_t> indices(wanted);
  std::vector<double> squared(wanted);
  const std::size_t found = tree_->nearest(bd, wanted, indices.data(), squared.data());
  std::size_t kept = found;
  if (drops_one) {
    std::size_t drop = 0;  // results come nearest first
    if (exclude >= 0) {
      // If the member is not among the results, every result is at distance 0
      // from it (duplicates), and dropping the last one is the same thing.
      auto self = std::find(indices.begin(), indices.begin() + found, static_cast<std::size_t>(exclude));
      drop = self != indices.begin() + found ? self - indices.begin() : found - 1;
    }
    squared.erase(squared.begin() + drop);
    kept = found - 1;
  }
  return mean_distance(squared.data(), std::min<std::size_t>(kept, k_));
}

double brute_force_novelty_of_member(const double* bds, std::size_t count, std::size_t dims, std::size_t member,
                                     int k) {
  return brute_force(bds, count, dims, bds + dims * member, static_cast<long>(member), k);
}

double brute_force_novelty_of_point(const double* bds, std::size_t count, std::size_t dims, const double* bd, int k) {
  return brute_force(bds, count, dims, bd, -1, k);
}

double brute_force_novelty_of_point_dropping_nearest(const double* bds, std::size_t count, std::size_t dims,
                                                     const double* bd, int k) {
  return brute_force(bds, count, dims, bd, -1, k, 1);
}

}  // namespace serene
