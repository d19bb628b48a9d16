#include "tasks/hardmaze/maze_map.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "engine/asset_path.hpp"

namespace serene::hardmaze {

std::string default_map_path() { return find_asset("maze_hard.pbm", SERENE_HARDMAZE_MAP); }

MazeMap::MazeMap(const PbmImage& image, float world_size)
    : size_(image.width),
      fx_(image.width / world_size),
      stride_(image.width + 2 * kMargin),
      wall_(static_cast<std::size_t>(stride_) * stride_, 1),
      clearance_(wall_.size(), 0) {
  if (image.width != image.height)
    throw std::runtime_error("the maze map must be square, got " + std::to_string(image.width) + " x " +
                             std::to_string(image.height));
  if (image.width % 8 != 0) throw std::runtime_error("the maze map width must be a multiple of 8");
  for (int j = 0; j < size_; ++j)
    for (int i = 0; i < size_; ++i) wall_[cell(i, j)] = image.at(i, j);
  // libfastsim's reader skips the raster's last byte: its 8 pixels read as free.
  for (int i = size_ - 8; i < size_; ++i) wall_[cell(i, size_ - 1)] = 0;
  compute_clearance();
  for (int i = -kMargin; i < size_ + kMargin; ++i)
    world_.push_back(static_cast<float>(static_cast<unsigned>(i)) / fx_);
}

void MazeMap::compute_clearance() {
  // Two chamfer passes with unit weights on all 8 neighbours give the exact
  // Chebyshev distance. The outermost ring of cells is all wall.
  const std::ptrdiff_t n = stride_;
  std::vector<int> distance(wall_.size());
  for (std::size_t c = 0; c < wall_.size(); ++c) distance[c] = wall_[c] ? 0 : 1 << 20;
  for (std::ptrdiff_t y = 1; y < n - 1; ++y)
    for (std::ptrdiff_t x = 1; x < n - 1; ++x) {
      int& d = distance[y * n + x];
      for (std::ptrdiff_t o : {-n - 1, -n, -n + 1, std::ptrdiff_t{-1}}) d = std::min(d, distance[y * n + x + o] + 1);
    }
  for (std::ptrdiff_t y = n - 2; y >= 1; --y)
    for (std::ptrdiff_t x = n - 2; x >= 1; --x) {
      int& d = distance[y * n + x];
      for (std::ptrdiff_t o : {n + 1, n, n - 1, std::ptrdiff_t{1}}) d = std::min(d, distance[y * n + x + o] + 1);
    }
  for (std::size_t c = 0; c < wall_.size(); ++c) clearance_[c] = static_cast<std::uint8_t>(std::min(distance[c], 255));
}

}  // namespace serene::hardmaze
