// Geometric tag visibility: hand-checked views of the paper room and of a test room with a pillar,
// and the rule that decides the Borderline ones for the geometric sensor.
#include "engine/sensors/tag_visibility.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

using ::sar::test::paper_room;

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

// The decision rule for Borderline tags (the geometric sensor's), per criterion.

TEST(TagDecision, VisibleTagsAreAlwaysDecodedAndHiddenOnesNever) {
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  TagDecisionParams strict;
  strict.max_distance = 0.0;  // would reject any Borderline tag
  const TagViewDetail visible = inspect_tag(w, kinect(), looking_at(tag, 2.0, 0.0), tag);
  ASSERT_EQ(visible.view, TagView::Visible);
  EXPECT_TRUE(expect_decoded(visible, strict));
  const TagViewDetail hidden = inspect_tag(w, kinect(), looking_at(tag, 6.0, 0.0), tag);
  ASSERT_EQ(hidden.view, TagView::Hidden);
  EXPECT_FALSE(expect_decoded(hidden, TagDecisionParams{}));
}

TEST(TagDecision, BorderlineByRangeIsDecodedUpToTheDetectorsFiveMetres) {
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  const TagViewDetail near = inspect_tag(w, kinect(), looking_at(tag, 4.9, 0.0), tag);
  const TagViewDetail far = inspect_tag(w, kinect(), looking_at(tag, 5.1, 0.0), tag);
  ASSERT_EQ(near.view, TagView::Borderline);
  ASSERT_EQ(far.view, TagView::Borderline);
  EXPECT_TRUE(expect_decoded(near, TagDecisionParams{}));
  EXPECT_FALSE(expect_decoded(far, TagDecisionParams{}));
}

TEST(TagDecision, SteepViewsAreDecodedUpTo85DegreesWhenLargeEnough) {
  // From 1.5 m the foreshortened black square is 32 px wide at 80 deg and 19 px at 86 deg; from
  // 2 m at 86 deg, 12 px.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(0);
  const TagViewDetail at80 = inspect_tag(w, kinect(), looking_at(tag, 1.5, 80 * kDeg), tag);
  ASSERT_EQ(at80.view, TagView::Borderline);
  EXPECT_NEAR(at80.min_side_px, 32.0, 1.0);
  EXPECT_TRUE(expect_decoded(at80, TagDecisionParams{}));
  const TagViewDetail at86 = inspect_tag(w, kinect(), looking_at(tag, 1.5, 86 * kDeg), tag);
  ASSERT_EQ(at86.view, TagView::Borderline);
  EXPECT_NEAR(at86.min_side_px, 19.0, 1.0);
  EXPECT_FALSE(expect_decoded(at86, TagDecisionParams{}));
  TagDecisionParams any_angle;
  any_angle.max_facing_angle = 90 * kDeg;
  EXPECT_TRUE(expect_decoded(at86, any_angle)) << "only the angle rejects it";
  const TagViewDetail small = inspect_tag(w, kinect(), looking_at(tag, 2.0, 86 * kDeg), tag);
  EXPECT_NEAR(small.min_side_px, 12.0, 1.0);
  EXPECT_FALSE(expect_decoded(small, any_angle)) << "too small as well";
}

TEST(TagDecision, SmallTagsAreDecodedFromThirteenPixels) {
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(0);
  // From 3 m at 78 deg the foreshortened black square is 17 px wide.
  const TagViewDetail d = inspect_tag(w, kinect(), looking_at(tag, 3.0, 78 * kDeg), tag);
  ASSERT_EQ(d.view, TagView::Borderline);
  EXPECT_STREQ(d.reason, "near the size limit");
  TagDecisionParams rule;
  rule.min_side_px = d.min_side_px - 0.5;
  EXPECT_TRUE(expect_decoded(d, rule));
  rule.min_side_px = d.min_side_px + 0.5;
  EXPECT_FALSE(expect_decoded(d, rule));
  EXPECT_DOUBLE_EQ(decision_params_for(DetectorConfig{}).min_side_px, 0.765 * 17.0);
}

/// A search world's two tag sizes side by side on a 30 m wall: victim tag 300 (0.1 m, low) and
/// feature tag 100 (0.5 m).
const world::World& search_wall() {
  static const world::World w = world::parse_world(R"(name: search_wall
walls:
  - {name: north, center: [0.0, 5.1], size: [30.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [30.4, 0.2], height: 1.0}
  - {name: east, center: [15.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-15.1, 0.0], size: [0.2, 10.4], height: 1.0}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 300, on: north, face: -y, offset: -4.0, size: 0.1, z: 0.12}
  - {id: 100, on: north, face: -y, offset: 4.0}
start: {x: 0.0, y: 0.0, yaw: 1.5708}
)",
                                                   "search_wall.yaml");
  return w;
}

TEST(TagDecision, VictimTagsAreDecodedOnlyUpCloseAndFeatureTagsFromAfar) {
  // The rendered detector (sar calibrate detector --tag-size 0.1, clean) decodes a 0.1 m tag in
  // at least 90 % of renders to 3 m head-on, 2 m at 45 deg and 1.5 m at 60 deg, and never from
  // 4 m; a 0.5 m tag to the detector's 5 m at every angle up to 60 deg. The rule's 13 px floor
  // puts the 0.1 m tag's limits at 3.6, 2.6 and 1.8 m.
  const world::World& w = search_wall();
  const world::Tag& victim = *w.find_tag(300);
  const world::Tag& feature = *w.find_tag(100);
  const auto decoded = [&](const world::Tag& t, double d, double deg) {
    return expect_decoded(inspect_tag(w, kinect(), looking_at(t, d, deg * kDeg), t),
                          TagDecisionParams{});
  };
  for (const auto& [d, deg] :
       {std::pair{0.8, 0.0}, {1.5, 0.0}, {3.0, 0.0}, {2.0, 45.0}, {1.5, 60.0}})
    EXPECT_TRUE(decoded(victim, d, deg)) << d << " m, " << deg << " deg";
  for (const auto& [d, deg] : {std::pair{4.0, 0.0}, {3.0, 45.0}, {2.2, 60.0}})
    EXPECT_FALSE(decoded(victim, d, deg)) << d << " m, " << deg << " deg";
  for (const auto& [d, deg] : {std::pair{3.0, 0.0}, {4.8, 0.0}, {4.5, 45.0}, {4.5, 60.0}})
    EXPECT_TRUE(decoded(feature, d, deg)) << d << " m, " << deg << " deg";
}

TEST(TagDecision, ATagWhoseWhiteRingIsCutByTheImageBorderIsDecodedWhileItsBlackSquareIsIn) {
  // 4 m from tag 2, turned so that it lies at the image's left border: at 25.6 deg the printed
  // corners are out of frame and the black square's (64 px) ~7 px inside; at 26.5 deg they are
  // ~4 px out.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(2);
  const Pose2 ahead = looking_at(tag, 4.0, 0.0);
  const auto turned = [&](double deg) { return Pose2{ahead.x, ahead.y, ahead.yaw + deg * kDeg}; };
  const TagViewDetail ring_cut = inspect_tag(w, kinect(), turned(25.6), tag);
  ASSERT_EQ(ring_cut.view, TagView::Borderline);
  EXPECT_STREQ(ring_cut.reason, "partly out of frame");
  EXPECT_NEAR(ring_cut.frame_margin_px, 7.0, 1.5);
  EXPECT_TRUE(expect_decoded(ring_cut, TagDecisionParams{}));
  const TagViewDetail black_cut = inspect_tag(w, kinect(), turned(26.5), tag);
  ASSERT_EQ(black_cut.view, TagView::Borderline);
  EXPECT_NEAR(black_cut.frame_margin_px, -4.0, 1.5);
  EXPECT_FALSE(expect_decoded(black_cut, TagDecisionParams{}));
}

TEST(TagDecision, APillarMayHideTheWhiteRingAndAFewPercentOfTheBlackSquare) {
  // Camera at (x, 0.913) facing +y, tag 0's black square spans x = +-0.2 at y = 5, the pillar
  // x = +-0.1 at y = 1.9-2.1: its far corner hides black x <= x - (0.1 - x) / 0.2905.
  const world::World& w = pillar_room();
  const world::Tag& tag = *w.find_tag(0);
  const auto from = [&](double x) {
    return inspect_tag(w, kinect(), base_with_camera_at({x, 0.913}, kPi / 2), tag);
  };
  const TagViewDetail ring = from(0.23);  // hides x <= -0.2175: the white ring only
  ASSERT_EQ(ring.view, TagView::Borderline);
  EXPECT_STREQ(ring.reason, "partly occluded");
  EXPECT_EQ(ring.occluded_fraction, 0.0);
  EXPECT_TRUE(expect_decoded(ring, TagDecisionParams{}));
  const TagViewDetail edge = from(0.215);  // x <= -0.181: 5 % of the black square (2 rays of 33)
  ASSERT_EQ(edge.view, TagView::Borderline);
  EXPECT_NEAR(edge.occluded_fraction, 2.0 / 33.0, 1e-9);
  EXPECT_TRUE(expect_decoded(edge, TagDecisionParams{}));
  const TagViewDetail cell = from(0.2);  // x <= -0.144: 14 % (5 rays of 33)
  ASSERT_EQ(cell.view, TagView::Borderline);
  EXPECT_NEAR(cell.occluded_fraction, 5.0 / 33.0, 1e-9);
  EXPECT_FALSE(expect_decoded(cell, TagDecisionParams{}));
}

TEST(TagDecision, DecodedTagsAreTheVisibleOnesAndTheAcceptedBorderlineOnes) {
  const Pose2 start = paper_room().start;  // tags 19 (4.85 m) and 18 (5.33 m), both Borderline
  TagVisibilityParams params;
  EXPECT_EQ(decoded_tags(paper_room(), kinect(), start, params, TagDecisionParams{}), Ids{19});
  const Pose2 base{-3.0, 0.0, 0.0};
  EXPECT_EQ(decoded_tags(paper_room(), kinect(), base, params, TagDecisionParams{}),
            visible_tags(paper_room(), kinect(), base));
}

}  // namespace
}  // namespace sar::sensors
