// Exact-pixel checks of trivial draws: read-back orientation and the linear depth attachment.
#include "render/framebuffer.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "tests/support/gl_scene.h"

namespace sar::render {
namespace {

TEST(Framebuffer, ReadBackPutsTheTopRowFirst) {
  test::gl_scene();  // a current context
  Framebuffer fb(8, 6);
  fb.begin(0.0f, 0.0f, 1.0f);
  // Paint the top two rows (GL's y = 4..5, counted from the bottom) red.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 4, 8, 2);
  const float red[4] = {1, 0, 0, 1};
  glClearBufferfv(GL_COLOR, 0, red);
  glDisable(GL_SCISSOR_TEST);
  std::vector<std::uint8_t> rgb;
  fb.read_rgb(rgb);
  ASSERT_EQ(rgb.size(), 8u * 6u * 3u);
  for (int y = 0; y < 6; ++y) {
    const std::uint8_t* p = &rgb[static_cast<std::size_t>(y) * 8 * 3];
    if (y < 2) {
      EXPECT_EQ(p[0], 255) << "row " << y;
      EXPECT_EQ(p[2], 0) << "row " << y;
    } else {
      EXPECT_EQ(p[0], 0) << "row " << y;
      EXPECT_EQ(p[2], 255) << "row " << y;
    }
  }
}

TEST(Framebuffer, ClearedDepthReadsAsNoReturn) {
  test::gl_scene();
  Framebuffer fb(4, 4);
  fb.begin(0.5f, 0.5f, 0.5f);
  std::vector<float> depth;
  fb.read_depth(depth);
  ASSERT_EQ(depth.size(), 16u);
  for (float d : depth) EXPECT_EQ(d, 0.0f);
}

TEST(Framebuffer, RejectsAbsurdSizes) {
  test::gl_scene();
  EXPECT_THROW(Framebuffer(0, 10), LogicError);
  EXPECT_THROW(Framebuffer(10, 100000), LogicError);
}

}  // namespace
}  // namespace sar::render
