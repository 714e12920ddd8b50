// RowTracker (app/gui/row_tracker.h): the rows a cost-map panel rebuilds must hold every cell
// that changed, or the texture keeps stale cells.
#include "app/gui/row_tracker.h"

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace sar::gui {
namespace {

TEST(RowTracker, SpansEveryRowFirstAndAfterAResize) {
  RowTracker t;
  std::vector<std::uint8_t> cells(6 * 4, 0);
  RowSpan s = t.update(cells, 6, 4);
  EXPECT_EQ(s.first, 0);
  EXPECT_EQ(s.last, 4);
  EXPECT_TRUE(t.update(cells, 6, 4).empty()) << "nothing changed";
  cells.assign(6 * 5, 0);
  s = t.update(cells, 6, 5);
  EXPECT_EQ(s.first, 0);
  EXPECT_EQ(s.last, 5);
  t.reset();
  EXPECT_EQ(t.update(cells, 6, 5).last, 5);
}

TEST(RowSpan, FlippedCountsTheSameRowsFromTheOtherEnd) {
  // Grid rows 1 and 2 of 5 (south up) are image rows 2 and 3 (north down).
  const RowSpan image = RowSpan{1, 3}.flipped(5);
  EXPECT_EQ(image.first, 2);
  EXPECT_EQ(image.last, 4);
  const RowSpan all = RowSpan{0, 5}.flipped(5);
  EXPECT_EQ(all.first, 0);
  EXPECT_EQ(all.last, 5);
}

TEST(RowTracker, SpansFromTheFirstToTheLastChangedRow) {
  RowTracker t;
  std::vector<std::uint8_t> cells(10 * 20, 0);
  t.update(cells, 10, 20);
  cells[7 * 10 + 9] = 1;   // last cell of row 7
  cells[12 * 10 + 0] = 2;  // first cell of row 12
  const RowSpan s = t.update(cells, 10, 20);
  EXPECT_EQ(s.first, 7);
  EXPECT_EQ(s.last, 13);
}

TEST(RowTracker, AnImageRebuiltInItsSpansEqualsOneRebuiltWhole) {
  // A map revealed a few cells at a time, like the cost-map along an episode.
  const int w = 37, h = 23;
  std::mt19937 rng(5);
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(w) * h, 0), image(cells.size(), 9);
  RowTracker t;
  for (int step = 0; step < 300; ++step) {
    const int changes = static_cast<int>(rng() % 4);
    for (int k = 0; k < changes; ++k)
      cells[rng() % cells.size()] = static_cast<std::uint8_t>(rng() % 3);
    const RowSpan s = t.update(cells, w, h);
    for (int y = s.first; y < s.last; ++y)
      for (int x = 0; x < w; ++x) image[y * w + x] = cells[y * w + x];
    ASSERT_EQ(image, cells) << "after step " << step;
  }
}

}  // namespace
}  // namespace sar::gui
