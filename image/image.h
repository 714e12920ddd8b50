#pragma once
/// The 8-bit raster every PNG writer and reader in sar exchanges (renders, figures, goldens).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sar::image {

/// An 8-bit image with 1, 3 or 4 interleaved channels, rows top-down.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;

  /// Channel c of pixel (x, y).
  std::uint8_t at(int x, int y, int c) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

}  // namespace sar::image
