#pragma once
/// TagBitmap: the real tag36h11 bit pattern of one tag id, taken from the apriltag library.

#include <cstdint>
#include <vector>

namespace sar::world {

/// A tag's printed pattern: size x size cells (10 for tag36h11, the white ring included),
/// row 0 at the top as printed; 0 = black, 255 = white.
struct TagBitmap {
  int size = 0;
  std::vector<std::uint8_t> cells;

  /// Cell value at column x, row y.
  std::uint8_t at(int x, int y) const { return cells[static_cast<std::size_t>(y) * size + x]; }
};

/// Number of ids tag36h11 has (587).
int tag36h11_count();
/// The pattern of tag36h11 id; throws sar::Error when the id is out of range.
TagBitmap tag36h11_bitmap(int id);

}  // namespace sar::world
