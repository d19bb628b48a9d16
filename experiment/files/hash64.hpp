#pragma once
// A small, fast, non-cryptographic 64-bit hash of a stream of 64-bit words:
// it tells a checkpoint's genomes and bytes from others, not from an attacker.
#include <cstdint>
#include <string_view>

namespace serene {

class Hash64 {
 public:
  void add(std::uint64_t word) {
    state_ = (state_ ^ word) * 0x9E3779B97F4A7C15ull;
    state_ ^= state_ >> 29;
    ++words_;
  }
  // The SplitMix64 finaliser, over the state and the word count.
  std::uint64_t value() const {
    std::uint64_t z = state_ ^ (words_ * 0xD6E8FEB86659FD93ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_ = 0x243F6A8885A308D3ull;
  std::uint64_t words_ = 0;
};

// The hash of a byte string: its bytes as little-endian words, the last few
// one at a time.
inline std::uint64_t hash_bytes(std::string_view bytes) {
  Hash64 hash;
  std::size_t at = 0;
  for (; at + 8 <= bytes.size(); at += 8) {
    std::uint64_t word = 0;
    for (int b = 0; b < 8; ++b) word |= std::uint64_t(static_cast<unsigned char>(bytes[at + b])) << (8 * b);
    hash.add(word);
  }
  for (; at < bytes.size(); ++at) hash.add(static_cast<unsigned char>(bytes[at]));
  return hash.value();
}

}  // namespace serene
