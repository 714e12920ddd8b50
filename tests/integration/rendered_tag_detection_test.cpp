// The tags are real: apriltag, run on rendered Kinect RGB, finds exactly the tags that the
// world's geometry says are in view, where the camera model says they are.
#include <algorithm>
#include <iostream>
#include <numbers>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/sensors/tag_detector.h"
#include "engine/sensors/tag_visibility.h"
#include "tests/support/gl_scene.h"
#include "tests/support/poses.h"

namespace sar::test {
namespace {

std::string ids_text(const std::vector<int>& ids) {
  std::ostringstream s;
  s << "{";
  for (std::size_t i = 0; i < ids.size(); ++i) s << (i ? ", " : "") << ids[i];
  s << "}";
  return s.str();
}

std::vector<int> detected_ids(const std::vector<sensors::TagDetection>& detections) {
  std::vector<int> ids;
  for (const auto& d : detections) ids.push_back(d.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

struct Sighting {
  std::vector<sensors::TagDetection> detections;
  std::vector<int> visible;
  std::vector<int> borderline;
};

Sighting look(const Pose2& pose) {
  GlScene& g = gl_scene();
  static sensors::TagDetector detector(g.config.detector);
  sensors::RgbdFrame f;
  g.kinect->capture(pose, f);
  sensors::TagVisibilityParams params;
  params.min_side_px = sensors::min_side_px_for(g.config.detector);
  return {detector.detect(f, g.camera, g.world),
          sensors::visible_tags(g.world, g.camera, pose, params),
          sensors::borderline_tags(g.world, g.camera, pose, params)};
}

/// Hand-picked poses with no borderline tag: the detected set must equal the geometric one.
struct ExactCase {
  const char* name;
  Pose2 pose;
  std::vector<int> expect;  ///< checked by hand against paper_room.yaml
};

const ExactCase kExact[] = {
    {"north_wall_pair0", Pose2{-2.0, 3.3, std::numbers::pi / 2}, {0, 1}},
    {"east_wall_pair2", Pose2{3.0, 2.0, 0.0}, {4, 5}},
    {"box_east_face", Pose2{3.0, 0.0, std::numbers::pi}, {16, 17}},
    {"west_wall_from_the_box", Pose2{-2.2, 2.0, std::numbers::pi}, {14, 15}},
    {"south_wall", Pose2{2.0, -2.5, -std::numbers::pi / 2}, {8, 9}},
    {"empty_corner", Pose2{4.0, 4.0, std::numbers::pi / 4}, {}},
};

/// Names the case in test output instead of a byte dump.
void PrintTo(const ExactCase& c, std::ostream* os) { *os << c.name; }

class ExactDetection : public ::testing::TestWithParam<ExactCase> {};

TEST_P(ExactDetection, FindsExactlyTheTagsInView) {
  const ExactCase& c = GetParam();
  const Sighting s = look(c.pose);
  ASSERT_TRUE(s.borderline.empty()) << "pick a clearer pose: borderline " << ids_text(s.borderline);
  EXPECT_EQ(s.visible, c.expect) << "geometry disagrees with the hand check";
  EXPECT_EQ(detected_ids(s.detections), s.visible);
}

INSTANTIATE_TEST_SUITE_P(Poses, ExactDetection, ::testing::ValuesIn(kExact),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(RenderedTagDetection, AgreesWithGeometryFromManyPoses) {
  GlScene& g = gl_scene();
  int visible_total = 0, detected_total = 0, borderline_total = 0;
  ::testing::internal::CaptureStderr();  // the apriltag library must not talk to the terminal
  for (const Pose2& pose : free_poses(g.world, 120, g.config.robot.radius + 0.05, 11)) {
    const Sighting s = look(pose);
    const std::vector<int> got = detected_ids(s.detections);
    const std::set<int> got_set(got.begin(), got.end());
    for (int id : s.visible)
      EXPECT_TRUE(got_set.count(id)) << "tag " << id << " is in view but not detected from ("
                                     << pose.x << ", " << pose.y << ", " << pose.yaw << ")";
    for (int id : got) {
      const bool allowed =
          std::binary_search(s.visible.begin(), s.visible.end(), id) ||
          std::find(s.borderline.begin(), s.borderline.end(), id) != s.borderline.end();
      EXPECT_TRUE(allowed) << "tag " << id << " detected but geometry says hidden from (" << pose.x
                           << ", " << pose.y << ", " << pose.yaw << ")";
    }
    visible_total += static_cast<int>(s.visible.size());
    borderline_total += static_cast<int>(s.borderline.size());
    detected_total += static_cast<int>(got.size());
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  // Enough sightings that the sweep means something.
  EXPECT_GT(visible_total, 60);
  std::cout << "120 poses: " << visible_total << " visible, " << borderline_total << " borderline, "
            << detected_total << " detected\n";
}

TEST(RenderedTagDetection, CornersLandWhereTheCameraModelProjectsThem) {
  GlScene& g = gl_scene();
  const Pose2 pose{-2.0, 3.3, std::numbers::pi / 2};
  const Sighting s = look(pose);
  ASSERT_EQ(s.detections.size(), 2u);
  for (const auto& d : s.detections) {
    const world::Tag* tag = g.world.find_tag(d.id);
    ASSERT_NE(tag, nullptr);
    // The detector reports the black square's corners: 8 of the 10 printed cells.
    const auto printed = tag->corners();
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& c : printed) centre += c / 4.0;
    double worst = 0.0;
    for (const auto& corner_px : d.corners_px) {
      double best = 1e9;
      for (const auto& c : printed) {
        const auto p = g.camera.project(pose, centre + 0.8 * (c - centre));
        ASSERT_TRUE(p.has_value());
        best = std::min(best, (*p - corner_px).norm());
      }
      worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 1.0) << "tag " << d.id << ": a corner is " << worst << " px off";
    const auto c = g.camera.project(pose, centre);
    EXPECT_LT((*c - d.center_px).norm(), 1.0) << "tag " << d.id;
    // The pose estimate's range agrees with the geometry.
    const Eigen::Vector3d cam = g.camera.world_from_optical(pose).translation();
    EXPECT_NEAR(d.distance, (centre - cam).norm(), 0.03) << "tag " << d.id;
  }
}

TEST(RenderedTagDetection, ValidPairIsSeenWhenBothTagsAreInOneFrame) {
  GlScene& g = gl_scene();
  const Sighting both = look(Pose2{-2.0, 3.3, std::numbers::pi / 2});
  EXPECT_EQ(sensors::pairs_in_view(both.detections, g.world), std::vector<int>{0});
  EXPECT_TRUE(g.world.pairs[0].valid);
  // 1 m from the wall, turned so that tag 1 (the target) is just inside the frame's left edge
  // and tag 0 just outside it: one tag of the pair is no pair.
  const Sighting one = look(Pose2{-1.2, 4.08, std::numbers::pi / 2 + 0.175});
  ASSERT_EQ(one.visible, std::vector<int>{1}) << "borderline " << ids_text(one.borderline);
  ASSERT_EQ(detected_ids(one.detections), std::vector<int>{1});
  EXPECT_TRUE(sensors::pairs_in_view(one.detections, g.world).empty());
}

}  // namespace
}  // namespace sar::test
