#pragma once
// Division of non-negative ints by a fixed divisor as a multiply and a shift:
// the laser walk divides by its line's length at every jump, and a hardware
// division there is most of the walk's time.
#include <cstdint>

namespace serene::hardmaze {

class ExactDivisor {
 public:
  // divisor >= 1.
  explicit ExactDivisor(std::uint32_t divisor) : reciprocal_((std::uint64_t{1} << 32) / divisor + 1) {}

  // floor(n / divisor), exact whenever n * divisor < 2^32: with r = floor(2^32 / d) + 1,
  // n r / 2^32 exceeds n / d by less than n d / (d 2^32) < 1 / d, too little to reach
  // the next whole quotient.
  std::uint32_t divide(std::uint32_t n) const { return static_cast<std::uint32_t>((n * reciprocal_) >> 32); }

 private:
  std::uint64_t reciprocal_;
};

}  // namespace serene::hardmaze
