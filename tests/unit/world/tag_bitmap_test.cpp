// tag36h11 bitmaps from the apriltag library: size, the white and black rings, distinct codes,
// and ids out of range.
#include "engine/world/tag_bitmap.h"

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/error.h"

namespace sar::world {
namespace {

TEST(TagBitmap, Tag36h11HasFiveHundredEightySevenIds) { EXPECT_EQ(tag36h11_count(), 587); }

TEST(TagBitmap, EveryTagIsTenCellsWithAWhiteOuterAndABlackInnerRing) {
  for (const int id : {0, 1, 17, 300, 586}) {
    const TagBitmap b = tag36h11_bitmap(id);
    ASSERT_EQ(b.size, 10) << id;
    ASSERT_EQ(b.cells.size(), 100u) << id;
    for (int i = 0; i < 10; ++i) {
      for (const auto& [x, y] :
           {std::pair{i, 0}, std::pair{i, 9}, std::pair{0, i}, std::pair{9, i}})
        EXPECT_EQ(b.at(x, y), 255) << "id " << id << " outer (" << x << ", " << y << ")";
    }
    for (int i = 1; i < 9; ++i) {
      for (const auto& [x, y] :
           {std::pair{i, 1}, std::pair{i, 8}, std::pair{1, i}, std::pair{8, i}})
        EXPECT_EQ(b.at(x, y), 0) << "id " << id << " border (" << x << ", " << y << ")";
    }
    for (const std::uint8_t c : b.cells) EXPECT_TRUE(c == 0 || c == 255);
  }
}

/// The 36 data bits (the inner 6 x 6), row by row.
std::vector<std::uint8_t> payload(const TagBitmap& b) {
  std::vector<std::uint8_t> bits;
  for (int y = 2; y < 8; ++y)
    for (int x = 2; x < 8; ++x) bits.push_back(b.at(x, y));
  return bits;
}

TEST(TagBitmap, IdsHaveDistinctPayloadsThatAreNotUniform) {
  std::set<std::vector<std::uint8_t>> seen;
  for (int id = 0; id < 40; ++id) {
    const std::vector<std::uint8_t> bits = payload(tag36h11_bitmap(id));
    int white = 0;
    for (const std::uint8_t c : bits) white += c == 255;
    EXPECT_GT(white, 0) << id;
    EXPECT_LT(white, 36) << id;
    EXPECT_TRUE(seen.insert(bits).second) << "id " << id << " repeats an earlier pattern";
  }
}

TEST(TagBitmap, AnIdOutOfRangeIsAnErrorNamingTheRange) {
  for (const int id : {-1, 587, 100000}) {
    try {
      tag36h11_bitmap(id);
      ADD_FAILURE() << "no error for " << id;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::to_string(id)), std::string::npos) << what;
      EXPECT_NE(what.find("0..586"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace sar::world
