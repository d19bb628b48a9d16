#pragma once
// A binary PBM (P4) image: width x height pixels, row-major, 1 = set (black).
#include <cstdint>
#include <string>
#include <vector>

namespace serene::hardmaze {

struct PbmImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height, 0 or 1

  bool at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x] != 0; }
};

// Parses P4 data as the Netpbm format has it: the magic, whitespace, width and
// height (decimal, separated by whitespace: blanks, tabs, CR, LF, VT, FF, and
// comments from '#' to the end of the line, CR or LF), one whitespace character,
// then ceil(width/8) bytes per row, and nothing after them (one image a file).
// Throws std::runtime_error naming `source` and the problem: bad magic, no
// whitespace after it, bad size, truncated raster, bytes after the raster
// (named when a CR LF header or a comment before the raster put them there).
PbmImage parse_pbm(const std::string& bytes, const std::string& source);
// The same from a regular file of at most 64 MiB.
PbmImage read_pbm(const std::string& path);

}  // namespace serene::hardmaze
