// RenderedSensors' pipeline (submit / collect, two frames in flight) senses exactly what
// capture() senses, and last_frame() is always the whole frame last collected.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/sensors/geometric_sensors.h"
#include "engine/sensors/laser_scan.h"
#include "engine/sensors/rendered_sensors.h"
#include "engine/sensors/tag_detector.h"
#include "tests/support/gl_scene.h"
#include "tests/support/poses.h"

namespace sar::test {
namespace {

void expect_same(const sensors::SensorFrame& a, const sensors::SensorFrame& b) {
  EXPECT_EQ(a.pose.x, b.pose.x);
  EXPECT_EQ(a.pose.yaw, b.pose.yaw);
  ASSERT_EQ(a.scan.ranges.size(), b.scan.ranges.size());
  for (std::size_t i = 0; i < a.scan.ranges.size(); ++i)
    ASSERT_TRUE(a.scan.ranges[i] == b.scan.ranges[i] ||
                (std::isnan(a.scan.ranges[i]) && std::isnan(b.scan.ranges[i])))
        << "beam " << i;
  ASSERT_EQ(a.tags.size(), b.tags.size());
  for (std::size_t i = 0; i < a.tags.size(); ++i) {
    EXPECT_EQ(a.tags[i].id, b.tags[i].id);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(a.tags[i].corners_px[k], b.tags[i].corners_px[k]);
    EXPECT_EQ(a.tags[i].position_optical, b.tags[i].position_optical);
  }
  EXPECT_EQ(a.pairs, b.pairs);
}

/// Poses with tags in view among others, in a fixed order.
std::vector<Pose2> poses() {
  GlScene& g = gl_scene();
  std::vector<Pose2> p = {
      {-2.0, 3.3, 1.5707963267948966}, {3.0, 2.0, 0.0}, {3.0, 0.0, 3.141592653589793}};
  for (const Pose2& q : free_poses(g.world, 9, g.config.robot.radius + 0.05, 3)) p.push_back(q);
  return p;
}

/// Frames at every pose through submit/collect, keeping two pending as StepSensing does.
std::vector<sensors::SensorFrame> pipelined(sensors::Sensors& s, const std::vector<Pose2>& at) {
  std::vector<sensors::SensorFrame> out;
  sensors::SensorFrame f;
  int pending = 0;
  for (const Pose2& pose : at) {
    s.submit(pose);
    if (++pending == sensors::Sensors::kMaxPending) {
      s.collect(f);
      --pending;
      out.push_back(f);
    }
  }
  for (; pending > 0; --pending) {
    s.collect(f);
    out.push_back(f);
  }
  return out;
}

TEST(RenderedSensors, PipelinedFramesEqualCapturedOnes) {
  GlScene& g = gl_scene();
  sensors::RenderedSensors captured(*g.kinect, g.world, g.camera, g.config, 1);
  sensors::RenderedSensors piped(*g.kinect, g.world, g.camera, g.config, 1);
  const std::vector<Pose2> at = poses();
  const std::vector<sensors::SensorFrame> got = pipelined(piped, at);
  ASSERT_EQ(got.size(), at.size());
  sensors::SensorFrame f;
  int with_tags = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    captured.capture(at[i], f);
    expect_same(got[i], f);
    with_tags += f.tags.empty() ? 0 : 1;
  }
  EXPECT_GE(with_tags, 3);
}

TEST(RenderedSensors, FramesDrawnInPartsSenseAsWholeFramesDo) {
  // The sensors draw only the scan band and the tag regions; a whole frame searched in the same
  // regions must give the same scan and the same detections, bit for bit.
  GlScene& g = gl_scene();
  ASSERT_TRUE(g.config.detector.regions);
  sensors::RenderedSensors piped(*g.kinect, g.world, g.camera, g.config, 1);
  const std::vector<Pose2> at = poses();
  const std::vector<sensors::SensorFrame> got = pipelined(piped, at);
  sensors::TagDetector detector(g.config.detector);
  const sensors::ScanGeometry band(g.camera, g.config.scan);
  sensors::RgbdFrame whole;
  sensors::SensorFrame expected;
  int with_tags = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    g.kinect->capture(at[i], whole);
    expected.pose = at[i];
    band.from_depth(whole, expected.scan);
    detector.detect(whole, g.camera, g.world, at[i], expected.tags);
    std::sort(expected.tags.begin(), expected.tags.end(),
              [](const auto& a, const auto& b) { return a.id < b.id; });
    sensors::pairs_in_view(expected.tags, g.world, expected.pairs);
    expect_same(got[i], expected);
    with_tags += expected.tags.empty() ? 0 : 1;
  }
  EXPECT_GE(with_tags, 3);
}

TEST(RenderedSensors, LastFrameIsTheWholeFrameLastCollected) {
  GlScene& g = gl_scene();
  sensors::RenderedSensors s(*g.kinect, g.world, g.camera, g.config, 1);
  const std::vector<Pose2> at = poses();
  sensors::RgbdFrame whole;
  sensors::SensorFrame f;
  // Collected while the next frame is still being drawn: last_frame() draws it again.
  s.submit(at[0]);
  s.submit(at[1]);
  s.collect(f);
  const sensors::RgbdFrame first = s.last_frame();
  g.kinect->capture(at[0], whole);
  EXPECT_EQ(first.rgb, whole.rgb);
  EXPECT_EQ(first.grey, whole.grey);
  // The frame in flight was read back on the way and still senses as captured.
  s.collect(f);
  sensors::RenderedSensors reference(*g.kinect, g.world, g.camera, g.config, 1);
  sensors::SensorFrame expected;
  reference.capture(at[1], expected);
  expect_same(f, expected);
  // Collected last: completed from the framebuffer.
  s.capture(at[2], f);
  g.kinect->capture(at[2], whole);
  const sensors::RgbdFrame& last = s.last_frame();
  EXPECT_EQ(last.rgb, whole.rgb);
  ASSERT_EQ(last.depth.size(), whole.depth.size());
  for (std::size_t i = 0; i < whole.depth.size(); ++i)
    ASSERT_TRUE(last.depth[i] == whole.depth[i] ||
                (std::isnan(last.depth[i]) && std::isnan(whole.depth[i])))
        << i;
}

TEST(GeometricSensors, SubmitAndCollectEqualCapture) {
  GlScene& g = gl_scene();
  sensors::GeometricSensors piped(g.world, g.camera, g.config, 1);
  sensors::GeometricSensors captured(g.world, g.camera, g.config, 1);
  const std::vector<Pose2> at = poses();
  const std::vector<sensors::SensorFrame> got = pipelined(piped, at);
  sensors::SensorFrame f;
  for (std::size_t i = 0; i < at.size(); ++i) {
    captured.capture(at[i], f);
    expect_same(got[i], f);
  }
}

}  // namespace
}  // namespace sar::test
