// KinectRenderer's partial read-backs: the grey image is OpenCV's, the scan band and a completed
// frame equal a whole capture, and a frame begun and finished later equals one captured at once.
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

TEST(KinectRenderer, DepthRowsAndCompletionEqualAWholeCapture) {
  test::GlScene& g = test::gl_scene();
  const int first = 235, rows = 10;
  sensors::RgbdFrame whole, part;
  for (const Pose2& pose : poses()) {
    g.kinect->capture(pose, whole);
    g.kinect->capture_depth_rows(pose, part, first, rows);
    EXPECT_EQ(part.grey, whole.grey);
    expect_same_rows(part, whole, first, rows);
    g.kinect->complete(part);
    EXPECT_EQ(part.rgb, whole.rgb);
    expect_same_rows(part, whole, 0, whole.height);
  }
}

TEST(KinectRenderer, ABegunFrameFinishesAsACaptureWould) {
  test::GlScene& g = test::gl_scene();
  const int first = 235, rows = 10;
  sensors::RgbdFrame at_once, later;
  for (const Pose2& pose : poses()) {
    g.kinect->capture_depth_rows(pose, at_once, first, rows);
    g.kinect->begin(pose);
    g.kinect->finish_depth_rows(later, first, rows);
    EXPECT_EQ(later.grey, at_once.grey);
    expect_same_rows(later, at_once, first, rows);
  }
}

}  // namespace
}  // namespace sar::render
