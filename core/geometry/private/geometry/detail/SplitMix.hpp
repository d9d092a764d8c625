#pragma once
/// @file
/// @brief SplitMix64 (Steele, Lea, Flood 2014): a small seeded generator whose sequence is the
/// same on every platform and standard library, with uniform doubles in [0, 1) and indices.

#include <cstddef>
#include <cstdint>

namespace weldcell::geometry::detail {

class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// [0, n), n > 0.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n; }

 private:
  std::uint64_t state_;
};

}  // namespace weldcell::geometry::detail
