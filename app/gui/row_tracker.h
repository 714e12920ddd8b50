#pragma once
/// RowTracker: which rows of a cell grid changed since the last upload, so that a panel rebuilds
/// and uploads only those rows of its texture (the cost-map changes near the robot,
/// a few rows a step, while the whole 200 x 200 map was converted and uploaded twice a frame).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace sar::gui {

/// Grid rows [first, last); empty when first >= last.
struct RowSpan {
  int first = 0;
  int last = 0;
  bool empty() const { return first >= last; }
  /// The same rows counted from the other end of a grid `height` rows tall: a grid's rows run
  /// south to north, its image's north to south.
  RowSpan flipped(int height) const { return {height - last, height - first}; }
  /// Widens the span to hold row y.
  void add(int y) {
    if (empty()) {
      first = y;
      last = y + 1;
    } else {
      first = std::min(first, y);
      last = std::max(last, y + 1);
    }
  }
};

class RowTracker {
 public:
  /// Compares cells (width x height, row y at cells[y * width]) with those of the last call and
  /// keeps a copy: every row on the first call or after a change of size, else the span from the
  /// first to the last row that differs (empty when none does).
  RowSpan update(const std::vector<std::uint8_t>& cells, int width, int height) {
    RowSpan span;
    if (width != width_ || height != height_ || cells.size() != last_.size()) {
      span = {0, height};
    } else {
      const std::size_t w = static_cast<std::size_t>(width);
      for (int y = 0; y < height; ++y)
        if (std::memcmp(cells.data() + y * w, last_.data() + y * w, w) != 0) span.add(y);
    }
    last_.assign(cells.begin(), cells.end());
    width_ = width;
    height_ = height;
    return span;
  }
  /// Forgets the cells: the next update() spans every row.
  void reset() { width_ = height_ = -1; }

 private:
  std::vector<std::uint8_t> last_;
  int width_ = -1, height_ = -1;
};

}  // namespace sar::gui
