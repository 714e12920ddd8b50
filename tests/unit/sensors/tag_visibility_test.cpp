// Geometric tag visibility: hand-checked views of the paper room and of a test room with a pillar.
#include "engine/sensors/tag_visibility.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace sar::sensors {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

const world::World& paper_room() {
  static const world::World w =
      world::load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  return w;
}

/// 10 x 10 m like the paper room; a 0.2 m pillar at (0, 2); tag 0 mid north wall at (0, 4.999)
/// facing -y, tag 2 mid west wall at (-4.999, 0) facing +x.
const world::World& pillar_room() {
  static const world::World w = world::parse_world(R"(name: pillar_room
walls:
  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [10.4, 0.2], height: 1.0}
  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}
boxes:
  - {name: pillar, center: [0.0, 2.0], size: [0.2, 0.2], height: 1.0}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 0, on: north, face: -y, offset: 0.0}
  - {id: 2, on: west, face: +x, offset: 0.0}
start: {x: 0.0, y: -4.0, yaw: 1.5708}
)",
                                                   "pillar_room.yaml");
  return w;
}

const CameraModel& kinect() {
  static const CameraModel c = CameraModel::from_config(KinectConfig{});
  return c;
}

/// The base pose that puts the optical centre at cam (floor plane) looking along yaw.
Pose2 base_with_camera_at(const Eigen::Vector2d& cam, double yaw) {
  const Eigen::Vector2d mount = Pose2{0.0, 0.0, yaw}.to_world(kinect().mount.head<2>());
  return {cam.x() - mount.x(), cam.y() - mount.y(), yaw};
}

/// A base whose camera looks straight at the tag from `distance`, `angle` off its normal
/// (positive: towards the tag's right as seen from the front).
Pose2 looking_at(const world::Tag& tag, double distance, double angle) {
  const Eigen::Vector2d t = tag.center.head<2>();
  const Eigen::Vector2d cam =
      t + distance * (std::cos(angle) * tag.normal + std::sin(angle) * tag.right);
  const Eigen::Vector2d to_tag = t - cam;
  return base_with_camera_at(cam, std::atan2(to_tag.y(), to_tag.x()));
}

TagView view_of(const world::World& w, const Pose2& base, int id,
                const TagVisibilityParams& p = {}) {
  return classify_tag(w, kinect(), base, *w.find_tag(id), p);
}

using Ids = std::vector<int>;

TEST(TagVisibility, StartPoseSeesOnlyTheBoxWestFaceAndThatNearTheRangeLimit) {
  // From (-4, -4) facing north-east, tags 19 and 18 are 4.85 and 5.33 m away: in view, but
  // within 15 % of the 5 m range. Every other tag is out of the field of view or far.
  const Pose2 start = paper_room().start;
  EXPECT_EQ(visible_tags(paper_room(), kinect(), start), Ids{});
  EXPECT_EQ(borderline_tags(paper_room(), kinect(), start), (Ids{18, 19}));
  EXPECT_STREQ(inspect_tag(paper_room(), kinect(), start, *paper_room().find_tag(19)).reason,
               "near the range limit");
}

TEST(TagVisibility, FacingTheBoxWestFaceFromTwoMetresShowsItsPair) {
  const Pose2 base{-3.0, 0.0, 0.0};
  EXPECT_EQ(visible_tags(paper_room(), kinect(), base), (Ids{18, 19}));
  EXPECT_EQ(borderline_tags(paper_room(), kinect(), base), Ids{});
}

TEST(TagVisibility, FacingTheBoxEastFaceShowsItsPair) {
  const Pose2 base{3.5, 0.0, kPi};
  EXPECT_EQ(visible_tags(paper_room(), kinect(), base), (Ids{16, 17}));
  EXPECT_EQ(borderline_tags(paper_room(), kinect(), base), Ids{});
}

TEST(TagVisibility, FacingTheNorthWallInFrontOfPairZeroShowsExactlyThatPair) {
  // Camera at (-2, 2.913): tags 0 and 1 are 0.3 m left and right; tag 2 is 60 deg off axis.
  const Pose2 base{-2.0, 3.0, kPi / 2};
  EXPECT_EQ(visible_tags(paper_room(), kinect(), base), (Ids{0, 1}));
  EXPECT_EQ(borderline_tags(paper_room(), kinect(), base), Ids{});
}

TEST(TagVisibility, FacingSouthFromTheNorthSeesNoTagAtAll) {
  // The box hides the south wall's tags (and they are 8.6 m away); the box's tags face east
  // and west, so from the north they are seen from behind.
  const Pose2 base{0.0, 3.5, -kPi / 2};
  for (const world::Tag& tag : paper_room().tags)
    EXPECT_EQ(view_of(paper_room(), base, tag.id), TagView::Hidden) << "tag " << tag.id;
  EXPECT_STREQ(inspect_tag(paper_room(), kinect(), base, *paper_room().find_tag(16)).reason,
               "back-facing");
  EXPECT_STREQ(inspect_tag(paper_room(), kinect(), base, *paper_room().find_tag(9)).reason,
               "occluded at the centre");
}

TEST(TagVisibility, FacingNorthFromBehindTheBoxSeesNoTagAtAll) {
  const Pose2 base{0.0, -3.0, kPi / 2};
  for (const world::Tag& tag : paper_room().tags)
    EXPECT_EQ(view_of(paper_room(), base, tag.id), TagView::Hidden) << "tag " << tag.id;
}

TEST(TagVisibility, PillarInTheLineOfSightHidesTheTagPartlyOrWholly) {
  // Camera 4.09 m from tag 0 facing +y; the pillar at y = 2 is 0.266 of the way there.
  const world::World& w = pillar_room();
  EXPECT_EQ(view_of(w, base_with_camera_at({0.0, 0.913}, kPi / 2), 0), TagView::Hidden);
  // From x = 0.2 the ray to the centre passes the pillar at x = 0.147, to the left edge at 0.09.
  const Pose2 grazing = base_with_camera_at({0.2, 0.913}, kPi / 2);
  EXPECT_EQ(view_of(w, grazing, 0), TagView::Borderline);
  EXPECT_STREQ(inspect_tag(w, kinect(), grazing, *w.find_tag(0)).reason, "partly occluded");
  EXPECT_EQ(view_of(w, base_with_camera_at({1.0, 0.913}, kPi / 2), 0), TagView::Visible);
}

TEST(TagVisibility, RangeLimitHasABorderlineBandOfFifteenPercent) {
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 4.0, 0.0), tag), TagView::Visible);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 4.6, 0.0), tag), TagView::Borderline);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 5.6, 0.0), tag), TagView::Borderline);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 6.0, 0.0), tag), TagView::Hidden);
  const TagViewDetail far = inspect_tag(w, kinect(), looking_at(tag, 6.0, 0.0), tag);
  EXPECT_STREQ(far.reason, "beyond range");
  EXPECT_NEAR(far.distance, std::hypot(6.0, 0.35 - 0.297), 1e-9);
}

TEST(TagVisibility, SteepViewsAreBorderlineNotHidden) {
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(0);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 2.0, 60 * kDeg), tag), TagView::Visible);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 2.0, -65 * kDeg), tag), TagView::Visible);
  const TagViewDetail steep = inspect_tag(w, kinect(), looking_at(tag, 2.0, 72 * kDeg), tag);
  EXPECT_EQ(steep.view, TagView::Borderline);
  EXPECT_STREQ(steep.reason, "near the facing limit");
  EXPECT_NEAR(steep.facing_angle, 72 * kDeg, 0.1 * kDeg);
  // apriltag still decodes big tags at 85 deg; only the size criterion can hide them.
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 2.0, 85 * kDeg), tag), TagView::Borderline);
}

TEST(TagVisibility, SizeLimitHasABorderlineBandAboveItAndAHardFloorBelow) {
  // Fronto-parallel at 2 m the black square is fx * 0.4 / 2 = 117.9 px.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  const Pose2 base = looking_at(tag, 2.0, 0.0);
  const TagViewDetail d = inspect_tag(w, kinect(), base, tag);
  EXPECT_NEAR(d.min_side_px, kinect().intrinsics.fx * 0.4 / 2.0, 0.01 * 117.9);
  TagVisibilityParams p;
  p.min_side_px = 100.0;
  EXPECT_EQ(classify_tag(w, kinect(), base, tag, p), TagView::Visible);
  p.min_side_px = 110.0;  // 117.9 < 1.15 * 110
  EXPECT_EQ(classify_tag(w, kinect(), base, tag, p), TagView::Borderline);
  p.min_decodable_side_px = 120.0;
  EXPECT_EQ(classify_tag(w, kinect(), base, tag, p), TagView::Hidden);
  EXPECT_STREQ(inspect_tag(w, kinect(), base, tag, p).reason, "too small to decode");
}

TEST(TagVisibility, TagCutByTheImageBorderIsBorderlineAndOutsideItHidden) {
  // 4 m from tag 2, the printed square spans +-3.6 deg; the half field of view is 28.5 deg.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  const Pose2 ahead = looking_at(tag, 4.0, 0.0);
  const auto turned = [&](double deg) { return Pose2{ahead.x, ahead.y, ahead.yaw + deg * kDeg}; };
  EXPECT_EQ(classify_tag(w, kinect(), turned(20), tag), TagView::Visible);
  EXPECT_EQ(classify_tag(w, kinect(), turned(-20), tag), TagView::Visible);
  EXPECT_EQ(classify_tag(w, kinect(), turned(27), tag), TagView::Borderline);
  EXPECT_STREQ(inspect_tag(w, kinect(), turned(27), tag).reason, "partly out of frame");
  EXPECT_EQ(classify_tag(w, kinect(), turned(-32), tag), TagView::Hidden);
  EXPECT_EQ(classify_tag(w, kinect(), turned(180), tag), TagView::Hidden);
  EXPECT_STREQ(inspect_tag(w, kinect(), turned(180), tag).reason, "behind the camera");
}

TEST(TagVisibility, CloseUpTagThatOverflowsTheImageIsBorderline) {
  // At 0.5 m the printed square's top (0.25 m above the camera) is outside the 44 deg vertical
  // view.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 0.5, 0.0), tag), TagView::Borderline);
  EXPECT_EQ(classify_tag(w, kinect(), looking_at(tag, 1.0, 0.0), tag), TagView::Visible);
}

TEST(TagVisibility, MinimumSideFollowsTheDetectorDecimation) {
  DetectorConfig c;
  EXPECT_DOUBLE_EQ(min_side_px_for(c), 17.0);
  c.decimate = 1.0;
  EXPECT_DOUBLE_EQ(min_side_px_for(c), 14.0);
  c.decimate = 4.0;
  EXPECT_DOUBLE_EQ(min_side_px_for(c), 34.0);
}

}  // namespace
}  // namespace sar::sensors
