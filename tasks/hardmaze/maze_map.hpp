#pragma once
// The maze as libfastsim sees it: a square occupancy grid over a square
// world, origin top-left, y down, pixels outside the image are walls.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tasks/hardmaze/pbm_image.hpp"

namespace serene::hardmaze {

// roundf(v) as an int (halves away from zero), without a libm call; exact
// for |v| < 2^31: below 2^23, v - trunc(v) is exact; above, v is whole.
inline int round_half_away(float v) {
  const int truncated = static_cast<int>(v);
  const float fraction = v - static_cast<float>(truncated);
  return truncated + (fraction >= 0.5f) - (fraction <= -0.5f);
}

// The maze bitmap shipped in tasks/hardmaze/assets (installed: share/serene).
std::string default_map_path();

class MazeMap {
 public:
  // Throws std::runtime_error if the image is not square or its width is not
  // a multiple of 8 (libfastsim refuses both).
  MazeMap(const PbmImage& image, float world_size);

  int pixels() const { return size_; }
  float pixels_per_unit() const { return fx_; }

  // libfastsim's real_to_pixel: (int) roundf(v * fx), a signed conversion
  // (what its (unsigned) cast does on x86-64 for negative values).
  int to_pixel(float v) const { return round_half_away(v * fx_); }
  // libfastsim's pixel_to_real: (unsigned) i / fx in float, for any pixel
  // of the grid (-kMargin <= i < pixels() + kMargin). Kept in a table: every
  // laser hit converts two, and a division is slow.
  float to_world(int i) const { return world_[i + kMargin]; }

  // Wall at pixel (i, j)? Anything within kMargin pixels outside the map
  // reads as a wall; farther out is out of reach of every sensor.
  bool wall(int i, int j) const { return wall_[cell(i, j)] != 0; }
  // The same by cell index; neighbours are +-1 (x) and +-stride() (y) away.
  std::size_t cell(int i, int j) const { return static_cast<std::size_t>(j + kMargin) * stride_ + i + kMargin; }
  std::ptrdiff_t stride() const { return stride_; }
  bool wall_at(std::size_t cell) const { return wall_[cell] != 0; }
  // Chebyshev distance from a cell to the nearest wall pixel (0 on a wall,
  // capped at 255): every pixel closer than that is free. Lets the sensors
  // skip free space without changing what they find.
  int clearance_at(std::size_t cell) const { return clearance_[cell]; }

  // Farthest a query may lie outside the map (the laser range is 34 pixels).
  static constexpr int kMargin = 48;

 private:
  void compute_clearance();

  int size_;
  float fx_;
  int stride_;
  std::vector<std::uint8_t> wall_;       // (size + 2 margin)^2, 1 = wall
  std::vector<std::uint8_t> clearance_;  // same cells
  std::vector<float> world_;             // to_world of pixels -kMargin, -kMargin + 1, ...
};

}  // namespace serene::hardmaze
