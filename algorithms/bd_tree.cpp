#include "algorithms/bd_tree.hpp"

#include <nanoflann.hpp>

#include <stdexcept>

namespace serene {

namespace {

// nanoflann's view of the contiguous BD buffer. Dims is nanoflann's
// compile-time dimension, or -1 for one known at run time only.
template <int Dims>
struct BdBuffer {
  const double* data;
  std::size_t count;
  std::size_t dims;
  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return data[(Dims > 0 ? static_cast<std::size_t>(Dims) : dims) * i + dim];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

template <int Dims>
struct KdTreeOf final : BdTree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, BdBuffer<Dims>>,
                                                    BdBuffer<Dims>, Dims, std::size_t>;
  BdBuffer<Dims> buffer;
  Index index;
  KdTreeOf(const double* bds, std::size_t count, std::size_t dims)
      : buffer{bds, count, dims},
        index(static_cast<int>(dims), buffer, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index.buildIndex();
  }
  std::size_t nearest(const double* bd, std::size_t wanted, std::size_t* indices, double* squared) const override {
    return index.knnSearch(bd, wanted, indices, squared);
  }
};

}  // namespace

std::unique_ptr<const BdTree> make_bd_tree(const double* bds, std::size_t count, std::size_t dims) {
  if (dims < 1) throw std::invalid_argument("a BD tree needs BDs of at least one dimension");
  if (dims == 2) return std::make_unique<KdTreeOf<2>>(bds, count, dims);
  return std::make_unique<KdTreeOf<-1>>(bds, count, dims);
}

}  // namespace serene
