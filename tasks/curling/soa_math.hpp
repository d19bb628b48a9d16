#pragma once
// Small numeric helpers of the SoA physics.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace serene::curling::soa {

inline double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }
// Plain sqrt: no overflow to guard against here, and hypot is several times slower.
inline double length(double x, double y) { return std::sqrt(x * x + y * y); }
// Bitwise equality: a step that reproduces its state bit for bit, zeros' signs included, is a fixed point.
inline bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

}  // namespace serene::curling::soa
