#pragma once
/// Counter-based random draws: splitmix64 of a key, so a draw depends only on (seed, frame,
/// index) and a stream's state is a counter. Used where draws must not depend on how many came
/// before (the camera effects' pixels, the detection faults, the geometric detection draws).

#include <cstdint>

namespace sar {

/// splitmix64's output function (Steele, Lea, Flood 2014): a bijective 64-bit mix.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A uniform in [0, 1) from the top 53 bits of a word.
constexpr double unit_interval(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace sar
