#pragma once
/// Counter-based random draws: splitmix64 of a key, so a draw depends only on (seed, frame,
/// index) and a stream's state is a counter. Used where draws must not depend on how many came
/// before (the camera effects' pixels, the detection faults, the geometric detection draws).

#include <cstdint>
#include <sstream>
#include <string>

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

/// Draw `counter` of the stream `key`: a uniform in [0, 1).
constexpr double counter_uniform(std::uint64_t key, std::uint64_t counter) {
  return unit_interval(splitmix64(key ^ splitmix64(counter)));
}

/// A counter-based stream's whole state — its key (the mixed seed: a resume under another seed
/// still continues the saved stream) and its counter — as text, and back.
inline std::string counter_state(std::uint64_t key, std::uint64_t count) {
  return std::to_string(key) + " " + std::to_string(count);
}
/// Parses counter_state() text; false (and nothing changed) when it is not one.
inline bool parse_counter_state(const std::string& text, std::uint64_t& key, std::uint64_t& count) {
  std::istringstream in(text);
  std::uint64_t k = 0, n = 0;
  std::string rest;
  if (!(in >> k >> n) || (in >> rest) || text.find('-') != std::string::npos) return false;
  key = k;
  count = n;
  return true;
}

}  // namespace sar
