#include "render/depth_colormap.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace sar::render {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(DepthColormap, InvalidDepthIsBlackAndValidIsNot) {
  const image::Image img = colorize_depth({kNaN, 0.45f, 2.0f, 5.0f}, 4, 1, 0.45, 5.0);
  EXPECT_EQ(img.at(0, 0, 0) + img.at(0, 0, 1) + img.at(0, 0, 2), 0);
  for (int x = 1; x < 4; ++x) EXPECT_GT(img.at(x, 0, 0) + img.at(x, 0, 1) + img.at(x, 0, 2), 60);
}

TEST(DepthColormap, NearIsBlueAndFarIsRed) {
  const image::Image img = colorize_depth({1.0f, 4.5f}, 2, 1, 0.45, 5.0);
  EXPECT_GT(img.at(0, 0, 2), img.at(0, 0, 0));
  EXPECT_GT(img.at(1, 0, 0), img.at(1, 0, 2));
}

TEST(DepthColormap, MillimetresRoundAndInvalidIsZero) {
  const auto mm =
      depth_to_millimetres({kNaN, 0.4504f, 1.2346f, 70.0f, std::numeric_limits<float>::infinity()});
  EXPECT_EQ(mm, (std::vector<std::uint16_t>{0, 450, 1235, 65535, 0}));
}

}  // namespace
}  // namespace sar::render
