#include "tasks/hardmaze/pbm_image.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace serene::hardmaze {

namespace {

namespace fs = std::filesystem;

// 64 MiB: a 23 000 x 23 000 image, far past any maze.
constexpr std::uintmax_t kMaxPbmBytes = std::uintmax_t{1} << 26;

class HeaderReader {
 public:
  HeaderReader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  // Skips whitespace and comments, then reads a positive decimal number.
  int number(const char* what) {
    skip_space_and_comments();
    long value = 0;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(static_cast<unsigned char>(bytes_[pos_]))) {
      value = value * 10 + (bytes_[pos_++] - '0');
      if (value > 1 << 20) fail(std::string(what) + " is too large");
    }
    if (pos_ == start) fail(std::string("missing ") + what);
    if (value <= 0) fail(std::string(what) + " must be positive");
    return static_cast<int>(value);
  }
  std::size_t raster_start() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_])))
      fail("expected one whitespace character before the raster");
    return pos_ + 1;
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(source_ + ": not a valid P4 PBM image: " + problem);
  }

 private:
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {  // to the end of the line, CR or LF
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  const std::string& bytes_;
  const std::string& source_;
  std::size_t pos_ = 2;  // after the magic
};

}  // namespace

PbmImage parse_pbm(const std::string& bytes, const std::string& source) {
  HeaderReader header(bytes, source);
  if (bytes.compare(0, 2, "P4") != 0) header.fail("the file does not start with P4");
  if (bytes.size() == 2 || !(std::isspace(static_cast<unsigned char>(bytes[2])) || bytes[2] == '#'))
    header.fail("the magic P4 is not followed by whitespace");
  PbmImage image;
  image.width = header.number("width");
  image.height = header.number("height");
  const std::size_t start = header.raster_start();
  const std::size_t row_bytes = (static_cast<std::size_t>(image.width) + 7) / 8;
  const std::size_t raster_bytes = row_bytes * image.height;
  if (bytes.size() < start + raster_bytes)
    header.fail("raster truncated: expected " + std::to_string(raster_bytes) + " bytes, found " +
                std::to_string(bytes.size() > start ? bytes.size() - start : 0));
  // One image, exactly: bytes past the raster mean that it starts where the
  // writer did not put it.
  if (bytes.size() > start + raster_bytes) {
    const std::size_t extra_bytes = bytes.size() - start - raster_bytes;
    const std::string extra =
        std::to_string(extra_bytes) + (extra_bytes == 1 ? " byte" : " bytes") + " after the raster";
    if (bytes[start - 1] == '\r' && bytes[start] == '\n')
      header.fail("the header ends with CR LF, but only one whitespace character may end it (DOS line ends?): " +
                  extra);
    if (bytes[start] == '#') header.fail("a comment between the height and the raster: " + extra);
    header.fail(extra);
  }
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto byte = static_cast<unsigned char>(bytes[start + y * row_bytes + x / 8]);
      image.pixels[static_cast<std::size_t>(y) * image.width + x] = (byte >> (7 - x % 8)) & 1;
    }
  return image;
}

PbmImage read_pbm(const std::string& path) {
  // Opening a FIFO would wait for a writer; a device may never end.
  std::error_code error;
  if (fs::exists(path, error) && !fs::is_regular_file(path, error))
    throw std::runtime_error("cannot read map " + path + ": not a regular file");
  if (fs::exists(path, error) && fs::file_size(path, error) > kMaxPbmBytes)
    throw std::runtime_error("map " + path + " is larger than " + std::to_string(kMaxPbmBytes >> 20) + " MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read map " + path);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return parse_pbm(bytes.str(), path);
}

}  // namespace serene::hardmaze
