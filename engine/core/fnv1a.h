#pragma once
/// FNV-1a, 64 bits: the hash of config_hash and of an experiment run's key.

#include <cstdint>
#include <string_view>

namespace sar {

/// 64-bit FNV-1a of the bytes of text; from `h`, the hash of the bytes before text, it hashes
/// their concatenation (fnv1a64(b, fnv1a64(a)) == fnv1a64(a + b)).
constexpr std::uint64_t fnv1a64(std::string_view text, std::uint64_t h = 14695981039346656037ull) {
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace sar
