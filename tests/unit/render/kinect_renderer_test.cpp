// KinectRenderer's partial draws and read-backs: the grey image is OpenCV's, the scan band, the
// grey rects and a completed frame equal a whole capture, and a frame begun and finished later
// equals one captured at once.
#include "render/kinect_renderer.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/support/gl_scene.h"
#include "tests/support/poses.h"

namespace sar::render {
namespace {

/// Equal floats, NaN equal to NaN.
bool same_depth(float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Rows [first, first + rows) of two depth images agree exactly.
void expect_same_rows(const sensors::RgbdFrame& a, const sensors::RgbdFrame& b, int first,
                      int rows) {
  for (int v = first; v < first + rows; ++v)
    for (int u = 0; u < a.width; ++u)
      ASSERT_TRUE(same_depth(a.depth_at(u, v), b.depth_at(u, v)))
          << "pixel (" << u << ", " << v << ")";
}

std::vector<Pose2> poses() {
  test::GlScene& g = test::gl_scene();
  std::vector<Pose2> p = test::free_poses(g.world, 12, g.config.robot.radius + 0.05, 5);
  p.push_back({-2.0, 3.3, 1.5707963267948966});  // both tags of pair 0, 1.7 m away
  return p;
}

TEST(KinectRenderer, GreyIsOpenCvsGreyOfTheRgb) {
  test::GlScene& g = test::gl_scene();
  sensors::RgbdFrame f;
  for (const Pose2& pose : poses()) {
    g.kinect->capture(pose, f);
    ASSERT_EQ(f.grey.size(), static_cast<std::size_t>(f.width) * f.height);
    cv::Mat grey;
    cv::cvtColor(cv::Mat(f.height, f.width, CV_8UC3, f.rgb.data()), grey, cv::COLOR_RGB2GRAY);
    ASSERT_TRUE(grey.isContinuous());
    EXPECT_EQ(std::memcmp(grey.data, f.grey.data(), f.grey.size()), 0);
  }
}

/// The scan band of the paper's Kinect, with the grey image whole.
sensors::FrameParts band_and_whole_grey() {
  sensors::FrameParts parts;
  parts.first_row = 235;
  parts.rows = 10;
  return parts;
}

/// The grey of two frames agrees inside r.
void expect_same_grey(const sensors::RgbdFrame& a, const sensors::RgbdFrame& b,
                      const sensors::PixelRect& r) {
  for (int v = r.y0; v < r.y1; ++v)
    for (int u = r.x0; u < r.x1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * a.width + u;
      ASSERT_EQ(a.grey[i], b.grey[i]) << "pixel (" << u << ", " << v << ")";
    }
}

TEST(KinectRenderer, DepthRowsAndCompletionEqualAWholeCapture) {
  test::GlScene& g = test::gl_scene();
  const sensors::FrameParts parts = band_and_whole_grey();
  sensors::RgbdFrame whole, part;
  for (const Pose2& pose : poses()) {
    g.kinect->capture(pose, whole);
    g.kinect->capture_parts(pose, part, parts);
    EXPECT_EQ(part.grey, whole.grey);
    expect_same_rows(part, whole, parts.first_row, parts.rows);
    ASSERT_TRUE(g.kinect->complete(part));
    EXPECT_EQ(part.rgb, whole.rgb);
    expect_same_rows(part, whole, 0, whole.height);
  }
}

TEST(KinectRenderer, ABegunFrameFinishesAsACaptureWould) {
  test::GlScene& g = test::gl_scene();
  sensors::FrameParts parts = band_and_whole_grey();
  sensors::RgbdFrame at_once, later;
  for (const bool whole_grey : {true, false}) {
    parts.whole_grey = whole_grey;
    parts.grey = {{64, 40, 256, 200}, {400, 224, 640, 480}};
    for (const Pose2& pose : poses()) {
      g.kinect->capture_parts(pose, at_once, parts);
      g.kinect->begin(pose, parts);
      g.kinect->finish_parts(later);
      if (whole_grey) {
        EXPECT_EQ(later.grey, at_once.grey);
      }
      for (const sensors::PixelRect& r : parts.grey) expect_same_grey(later, at_once, r);
      expect_same_rows(later, at_once, parts.first_row, parts.rows);
    }
  }
}

TEST(KinectRenderer, PartsDrawnAloneAreThePixelsOfTheWholeFrame) {
  // Scissored draws must not change a pixel inside their boxes: rects that cross the scan band,
  // touch the frame's edges, are one pixel wide or reach past the frame (clipped).
  test::GlScene& g = test::gl_scene();
  sensors::FrameParts parts = band_and_whole_grey();
  parts.whole_grey = false;
  parts.grey = {{0, 0, 96, 64},
                {120, 200, 250, 300},
                {300, 236, 301, 244},
                {560, 400, 700, 520},
                {320, 8, 328, 480}};
  const sensors::PixelRect clipped{560, 400, 640, 480};
  sensors::RgbdFrame whole, part;
  for (const Pose2& pose : poses()) {
    g.kinect->capture(pose, whole);
    g.kinect->capture_parts(pose, part, parts);
    ASSERT_EQ(part.grey.size(), whole.grey.size());
    for (const sensors::PixelRect& r : parts.grey)
      expect_same_grey(part, whole, r.x1 > whole.width ? clipped : r);
    expect_same_rows(part, whole, parts.first_row, parts.rows);
    // Drawn in parts, the framebuffer cannot complete it: the frame is drawn again whole.
    EXPECT_FALSE(g.kinect->complete(part));
  }
}

TEST(KinectRenderer, ABandAloneLeavesTheGreyImageSized) {
  // No tag can be in view: only the scan band is drawn, and the grey image still has the frame's
  // size (the detector reads none of it).
  test::GlScene& g = test::gl_scene();
  sensors::FrameParts parts = band_and_whole_grey();
  parts.whole_grey = false;
  sensors::RgbdFrame whole, part;
  for (const Pose2& pose : poses()) {
    g.kinect->capture(pose, whole);
    g.kinect->capture_parts(pose, part, parts);
    EXPECT_EQ(part.grey.size(), static_cast<std::size_t>(part.width) * part.height);
    expect_same_rows(part, whole, parts.first_row, parts.rows);
  }
}

}  // namespace
}  // namespace sar::render
