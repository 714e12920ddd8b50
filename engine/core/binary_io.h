#pragma once
/// BinaryWriter / BinaryReader: little-endian fixed-width fields, length-prefixed strings and
/// arrays, for sar's binary files (checkpoints and the episode snapshot inside them).
///
/// A str or [T] is a u64 count followed by that many bytes / values. Doubles are stored as their
/// IEEE-754 bits, so a value reads back bit for bit (NaN payloads and -0 included).

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace sar {

/// Appends fields to a byte string.
class BinaryWriter {
 public:
  /// The low `bytes` bytes of v, least significant first.
  void u(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFU));
  }
  void i32(int v) { u(static_cast<std::uint32_t>(v), 4); }
  void f64(double v) { u(std::bit_cast<std::uint64_t>(v), 8); }
  void str(std::string_view s) {
    u(s.size(), 8);
    out_ += s;
  }
  void ints(const std::vector<int>& v) {
    u(v.size(), 8);
    for (int x : v) i32(x);
  }
  void doubles(const std::vector<double>& v) {
    u(v.size(), 8);
    for (double x : v) f64(x);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

/// Reads fields from [begin, end) of a byte string. Every overrun, and every count longer than
/// what is left, throws sar::Error "<where>: corrupt <what>: ..." before anything is allocated.
class BinaryReader {
 public:
  /// where: the file named in messages; what: the kind of data ("checkpoint").
  BinaryReader(const std::string& bytes, std::size_t begin, std::size_t end, std::string where,
               std::string what)
      : bytes_(bytes), pos_(begin), end_(end), where_(std::move(where)), what_(std::move(what)) {}

  std::uint64_t u(int n, const char* field) {
    if (end_ - pos_ < static_cast<std::size_t>(n))
      fail(std::string("'") + field + "' runs past the end");
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i)
      v |= std::uint64_t{static_cast<unsigned char>(bytes_[pos_ + i])} << (8 * i);
    pos_ += n;
    return v;
  }
  int i32(const char* field) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(u(4, field)));
  }
  double f64(const char* field) { return std::bit_cast<double>(u(8, field)); }
  /// A u64 count of elements of element_bytes each, checked against what is left.
  std::uint64_t count(const char* field, std::size_t element_bytes) {
    const std::uint64_t n = u(8, field);
    if (n > (end_ - pos_) / element_bytes)
      fail(std::string("'") + field + "' claims " + std::to_string(n) + " entries, more than the " +
           std::to_string(end_ - pos_) + " bytes left hold");
    return n;
  }
  std::string str(const char* field) {
    const std::uint64_t n = count(field, 1);
    std::string s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<int> ints(const char* field) {
    std::vector<int> v(count(field, 4));
    for (int& x : v) x = i32(field);
    return v;
  }
  std::vector<double> doubles(const char* field) {
    std::vector<double> v(count(field, 8));
    for (double& x : v) x = f64(field);
    return v;
  }
  /// Bytes not read yet.
  std::size_t left() const { return end_ - pos_; }
  /// Throws sar::Error "<where>: corrupt <what>: message".
  [[noreturn]] void fail(const std::string& message) const {
    throw input_error(where_, 0, "corrupt " + what_ + ": " + message);
  }

 private:
  const std::string& bytes_;
  std::size_t pos_;
  std::size_t end_;
  std::string where_;
  std::string what_;
};

}  // namespace sar
