#include "tasks/antmaze/contact_pairs.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>
#include <vector>

namespace serene::antmaze {

namespace {

// Reorders the `width` numbers of every pair in `values` by `order`.
template <typename T>
void permute(T* values, int width, const std::vector<int>& order) {
  const std::vector<T> old(values, values + width * order.size());
  for (std::size_t p = 0; p < order.size(); ++p)
    std::copy_n(old.begin() + width * order[p], width, values + width * p);
}

}  // namespace

void order_pairs_like_the_broadphase(mjModel& m) {
  std::vector<int> order(m.npair);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::tie(m.pair_signature[a], m.pair_geom1[a], m.pair_geom2[a]) <
           std::tie(m.pair_signature[b], m.pair_geom1[b], m.pair_geom2[b]);
  });
  permute(m.pair_dim, 1, order);
  permute(m.pair_geom1, 1, order);
  permute(m.pair_geom2, 1, order);
  permute(m.pair_signature, 1, order);
  permute(m.pair_solref, mjNREF, order);
  permute(m.pair_solimp, mjNIMP, order);
  permute(m.pair_margin, 1, order);
  permute(m.pair_gap, 1, order);
  permute(m.pair_friction, 5, order);
}

}  // namespace serene::antmaze
