#pragma once
// Warm starting: every constraint of the scene has a slot in its table's
// block, which keeps its last normal and tangent impulses for the next step.
#include <cstdint>

#include "tasks/curling/soa_math.hpp"

namespace serene::curling::soa {

// The slots: motors, limits, ball-wall, ball-link, link 1 corner-wall (wall by wall).
inline constexpr int kMotorSlot = 0, kLimitSlot = 2, kBallWallSlot = 6, kBallLinkSlot = 10, kCornerSlot = 12;
inline constexpr int kSlots = 2 + 4 + 4 + 2 + 12;
// A table's block: [slot][normal, tangent].
inline constexpr int kWarmBlockSize = 2 * kSlots;
inline constexpr unsigned kBallWallSlots = 0xFu << kBallWallSlot, kBallLinkSlots = 0x3u << kBallLinkSlot,
                          kCornerSlots = 0xFFFu << kCornerSlot;

// The warm-start block of one table: this step's impulses replace last
// step's (a step touches a few of the entries, the others stay 0), noting
// whether any entry changed. `used` has bit e set if entry e may be nonzero.
class WarmStart {
 public:
  WarmStart(double* kept, std::uint64_t& used) : kept_(kept), used_(used), last_used_(used) { used_ = 0; }
  void keep(int slot, bool tangent, double impulse) {
    const int entry = 2 * slot + (tangent ? 1 : 0);
    changed_ = changed_ || !same_bits(kept_[entry], impulse);
    kept_[entry] = impulse;
    used_ |= std::uint64_t{1} << entry;
  }
  // Clears the entries of last step that this one left out; true if the
  // block is not what it was.
  bool finish() {
    for (std::uint64_t bits = last_used_ & ~used_; bits != 0; bits &= bits - 1) kept_[__builtin_ctzll(bits)] = 0.0;
    return changed_ || used_ != last_used_;
  }

 private:
  double* kept_;
  std::uint64_t& used_;
  const std::uint64_t last_used_;
  bool changed_ = false;
};

}  // namespace serene::curling::soa
