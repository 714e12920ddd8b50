#pragma once
/// Rgb: an 8-bit sRGB colour for the report figures, and the default series palette.

#include <array>
#include <cstddef>
#include <cstdint>

namespace sar::report {

/// An opaque 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// matplotlib's "tab10" colours, the default colour of series i (cycling after ten).
inline Rgb tab10(std::size_t i) {
  static constexpr std::array<Rgb, 10> kColors{{{31, 119, 180},
                                                {255, 127, 14},
                                                {44, 160, 44},
                                                {214, 39, 40},
                                                {148, 103, 189},
                                                {140, 86, 75},
                                                {227, 119, 194},
                                                {127, 127, 127},
                                                {188, 189, 34},
                                                {23, 190, 207}}};
  return kColors[i % kColors.size()];
}

}  // namespace sar::report
