// GeometricSensors in the paper room: a flat wall seen head-on gives one depth across the scan,
// the Kinect's near and far limits, the tags the visibility model expects decoded (sorted,
// projected; Borderline ones by the decision rule), the valid pairs in view, and Kinect noise
// that follows its seed and its saved state.
#include "engine/sensors/geometric_sensors.h"

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

using ::sar::test::paper_room;

CameraModel camera() { return CameraModel::from_config(KinectConfig{}); }

SensorFrame capture(const Pose2& pose, const Config& config = Config{}, std::uint64_t seed = 1) {
  GeometricSensors s(paper_room(), camera(), config, seed);
  SensorFrame f;
  s.capture(pose, f);
  return f;
}

/// Distance from the optical centre at pose to the north wall's face (y = 5) along y.
double to_north_wall(const Pose2& pose) {
  return 5.0 - camera().world_from_optical(pose).translation().y();
}

TEST(GeometricSensors, AWallSeenHeadOnHasOneDepthAcrossTheWholeScan) {
  const Pose2 pose{-3.0, 2.5, kHalfPi};  // facing the north wall, nothing in between
  const SensorFrame f = capture(pose);
  const double z = to_north_wall(pose);
  ASSERT_GT(z, 0.45);
  ASSERT_LT(z, 5.0);
  EXPECT_EQ(f.scan.ranges.size(), static_cast<std::size_t>(camera().intrinsics.width));
  EXPECT_EQ(f.pose.y, pose.y);
  for (std::size_t i = 0; i < f.scan.ranges.size(); ++i) {
    const double b = f.scan.bearings[i];
    ASSERT_TRUE(std::isfinite(f.scan.ranges[i])) << "beam " << i;
    // The range along the beam, times cos(bearing), is the perpendicular distance.
    EXPECT_NEAR(static_cast<double>(f.scan.ranges[i]) * std::cos(b), z, 1e-5) << "beam " << i;
  }
  // Beam 0 is the rightmost column: negative bearing.
  EXPECT_LT(f.scan.bearings.front(), 0.0);
  EXPECT_GT(f.scan.bearings.back(), 0.0);
}

TEST(GeometricSensors, AWallNearerThanTheMinimumIsTooNearAndOneBeyondTheMaximumIsNoReturn) {
  const SensorFrame near_wall = capture({-3.0, 4.7, kHalfPi});  // optical centre 0.39 m away
  ASSERT_LT(to_north_wall({-3.0, 4.7, kHalfPi}), 0.45);
  for (const float r : near_wall.scan.ranges) EXPECT_EQ(r, -std::numeric_limits<float>::infinity());

  // 9.5 m of open floor straight ahead (the outer beams reach the side walls).
  const SensorFrame far_wall = capture({-3.0, -4.4, kHalfPi});
  ASSERT_GT(to_north_wall({-3.0, -4.4, kHalfPi}), 5.0);
  int ahead = 0;
  for (std::size_t i = 0; i < far_wall.scan.ranges.size(); ++i) {
    if (std::abs(far_wall.scan.bearings[i]) > 0.1) continue;
    ++ahead;
    EXPECT_EQ(far_wall.scan.ranges[i], std::numeric_limits<float>::infinity()) << "beam " << i;
  }
  EXPECT_GT(ahead, 10);
}

TEST(GeometricSensors, ReportsExactlyTheDecodedTagsInIdOrderWhereTheCameraProjectsThem) {
  const Pose2 pose{-2.0, 3.3, kHalfPi};  // the north wall's tags, close up
  GeometricSensors sensors(paper_room(), camera(), Config{}, 1);
  SensorFrame f;
  sensors.capture(pose, f);
  ASSERT_FALSE(f.tags.empty());
  std::set<int> visible;
  for (const world::Tag& t : paper_room().tags)
    if (expect_decoded(inspect_tag(paper_room(), camera(), pose, t, sensors.visibility()),
                       sensors.decision()))
      visible.insert(t.id);
  std::set<int> reported;
  for (std::size_t i = 0; i < f.tags.size(); ++i) {
    const TagDetection& d = f.tags[i];
    if (i > 0) {
      EXPECT_LT(f.tags[i - 1].id, d.id);
    }
    reported.insert(d.id);
    const world::Tag* tag = nullptr;
    for (const world::Tag& t : paper_room().tags)
      if (t.id == d.id) tag = &t;
    ASSERT_NE(tag, nullptr);
    EXPECT_EQ(d.pair, tag->pair);
    const Eigen::Vector2d c = *camera().project(pose, tag->center);
    EXPECT_NEAR((d.center_px - c).norm(), 0.0, 1e-9) << "tag " << d.id;
    EXPECT_NEAR(d.distance, d.position_optical.norm(), 1e-12);
    EXPECT_NEAR(d.distance, (camera().world_from_optical(pose).translation() - tag->center).norm(),
                1e-9);
    EXPECT_TRUE(std::isnan(d.decision_margin)) << "no detector behind a geometric tag";
    // The four corners surround the centre.
    double cx = 0, cy = 0;
    for (const Eigen::Vector2d& p : d.corners_px) {
      cx += p.x() / 4;
      cy += p.y() / 4;
    }
    EXPECT_NEAR(cx, d.center_px.x(), 0.5);
    EXPECT_NEAR(cy, d.center_px.y(), 0.5);
  }
  EXPECT_EQ(reported, visible);
}

TEST(GeometricSensors, APairIsInViewOnlyWithBothOfItsTags) {
  const SensorFrame f = capture({-2.0, 3.3, kHalfPi});
  ASSERT_FALSE(f.pairs.empty());
  std::set<int> ids;
  for (const TagDetection& d : f.tags) ids.insert(d.id);
  for (const int p : f.pairs) {
    const world::TagPair& pair = paper_room().pairs[static_cast<std::size_t>(p)];
    EXPECT_TRUE(ids.count(pair.feature_id) == 1 && ids.count(pair.target_id) == 1) << "pair " << p;
  }
}

TEST(GeometricSensors, NoiseFollowsTheSeedAndTheSavedRandomState) {
  Config noisy;
  noisy.kinect.noise = true;
  const Pose2 pose{-3.0, 2.5, kHalfPi};
  EXPECT_EQ(capture(pose, noisy, 5).scan.ranges, capture(pose, noisy, 5).scan.ranges);
  EXPECT_NE(capture(pose, noisy, 5).scan.ranges, capture(pose, noisy, 6).scan.ranges);
  EXPECT_NE(capture(pose, noisy, 5).scan.ranges, capture(pose).scan.ranges);
  EXPECT_EQ(capture(pose, Config{}, 5).scan.ranges, capture(pose, Config{}, 6).scan.ranges)
      << "without noise the seed does not matter";

  GeometricSensors a(paper_room(), camera(), noisy, 9), b(paper_room(), camera(), noisy, 1);
  SensorFrame fa, fb;
  a.capture(pose, fa);
  b.restore_random_state(a.random_state());
  a.capture(pose, fa);
  b.capture(pose, fb);
  EXPECT_EQ(fa.scan.ranges, fb.scan.ranges);
}

TEST(GeometricSensors, ReportsTheBorderlineTagsTheDecisionRuleAccepts) {
  // From the start pose tags 19 (4.85 m) and 18 (5.33 m) are both near the range limit, so
  // Borderline; the detector's 5 m cut keeps 19.
  const SensorFrame f = capture(paper_room().start);
  ASSERT_EQ(f.tags.size(), 1u);
  EXPECT_EQ(f.tags[0].id, 19);
}

TEST(GeometricSensors, IsNamedGeometricAndDecidesWithTheDetectorMatchedRule) {
  GeometricSensors s(paper_room(), camera(), Config{}, 1);
  EXPECT_STREQ(s.name(), "geometric");
  EXPECT_EQ(s.visibility().distance_band, TagVisibilityParams{}.distance_band);
  EXPECT_EQ(s.visibility().min_side_px, min_side_px_for(Config{}.detector));
  EXPECT_EQ(s.decision().min_side_px, decision_params_for(Config{}.detector).min_side_px);
  Config coarse;
  coarse.detector.decimate = 4.0;
  GeometricSensors c(paper_room(), camera(), coarse, 1);
  EXPECT_EQ(c.decision().min_side_px, 0.765 * 34.0);
}

}  // namespace
}  // namespace sar::sensors
