// TagDetector on synthetic frames (no OpenGL): tag bitmaps painted fronto-parallel, known scale.
#include "engine/sensors/tag_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/world/tag_bitmap.h"
#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

using ::sar::test::paper_room;

const CameraModel& kinect() {
  static const CameraModel c = CameraModel::from_config(KinectConfig{});
  return c;
}

RgbdFrame grey_frame(std::uint8_t value = 128, int width = 640, int height = 480) {
  RgbdFrame f;
  f.width = width;
  f.height = height;
  f.rgb.assign(static_cast<std::size_t>(width) * height * 3, value);
  return f;
}

/// Paints tag36h11 `id` (10 x 10 cells, white ring included) with its top-left pixel at (x0, y0),
/// cell x cell pixels per cell, optionally with rows or columns reversed.
void paint_tag(RgbdFrame& f, int id, int x0, int y0, int cell, bool flip_rows = false,
               bool flip_cols = false) {
  const world::TagBitmap b = world::tag36h11_bitmap(id);
  for (int y = 0; y < b.size * cell; ++y)
    for (int x = 0; x < b.size * cell; ++x) {
      const int cx = flip_cols ? b.size - 1 - x / cell : x / cell;
      const int cy = flip_rows ? b.size - 1 - y / cell : y / cell;
      const std::size_t i = (static_cast<std::size_t>(y0 + y) * f.width + (x0 + x)) * 3;
      f.rgb[i] = f.rgb[i + 1] = f.rgb[i + 2] = b.at(cx, cy);
    }
}

/// The black square of a tag painted at (x0, y0): its edges in pixel-centre coordinates.
struct Square {
  double left, top, right, bottom;
};
Square black_square(int x0, int y0, int cell) {
  return {x0 + cell - 0.5, y0 + cell - 0.5, x0 + 9.0 * cell - 0.5, y0 + 9.0 * cell - 0.5};
}

const TagDetection* find(const std::vector<TagDetection>& dets, int id) {
  const auto it =
      std::find_if(dets.begin(), dets.end(), [id](const TagDetection& d) { return d.id == id; });
  return it == dets.end() ? nullptr : &*it;
}

TEST(TagDetector, DecodesAFrontoParallelTagWithCentreAndCornersInApriltagOrder) {
  RgbdFrame f = grey_frame();
  paint_tag(f, 3, 200, 150, 10);
  TagDetector detector;
  const auto dets = detector.detect(f, kinect(), paper_room());
  ASSERT_EQ(dets.size(), 1u);
  const TagDetection& d = dets[0];
  EXPECT_EQ(d.id, 3);
  EXPECT_EQ(d.pair, 1);
  EXPECT_EQ(d.role, world::TagRole::Target);
  EXPECT_EQ(d.hamming, 0);
  const Square s = black_square(200, 150, 10);
  // apriltag's edge refinement sits ~0.125 px up-left of a sharp edge (apriltag#334).
  constexpr double kTol = 0.3;
  EXPECT_NEAR(d.center_px.x(), 0.5 * (s.left + s.right), kTol);
  EXPECT_NEAR(d.center_px.y(), 0.5 * (s.top + s.bottom), kTol);
  // Counter-clockwise in the tag frame: bottom-left, bottom-right, top-right, top-left on screen.
  const Eigen::Vector2d expected[4] = {
      {s.left, s.bottom}, {s.right, s.bottom}, {s.right, s.top}, {s.left, s.top}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(d.corners_px[i].x(), expected[i].x(), kTol) << "corner " << i;
    EXPECT_NEAR(d.corners_px[i].y(), expected[i].y(), kTol) << "corner " << i;
  }
}

TEST(TagDetector, PoseDistanceMatchesThePinholeScaleOfTheBlackSquare) {
  RgbdFrame f = grey_frame();
  paint_tag(f, 0, 60, 100, 12);  // black side 96 px
  paint_tag(f, 1, 420, 260, 8);  // black side 64 px
  TagDetector detector;
  const auto dets = detector.detect(f, kinect(), paper_room());
  ASSERT_EQ(dets.size(), 2u);
  const Intrinsics& in = kinect().intrinsics;
  struct Case {
    int id, x0, y0, cell;
  };
  for (const Case c : {Case{0, 60, 100, 12}, Case{1, 420, 260, 8}}) {
    const TagDetection* d = find(dets, c.id);
    ASSERT_NE(d, nullptr) << c.id;
    const double side = 8.0 * c.cell;
    const double z = in.fx * paper_room().find_tag(c.id)->black_size() / side;
    const Square s = black_square(c.x0, c.y0, c.cell);
    const Eigen::Vector3d expected((0.5 * (s.left + s.right) - in.cx) * z / in.fx,
                                   (0.5 * (s.top + s.bottom) - in.cy) * z / in.fy, z);
    EXPECT_NEAR(d->position_optical.z(), z, 0.02 * z) << c.id;
    EXPECT_NEAR(d->distance, expected.norm(), 0.02 * expected.norm()) << c.id;
    EXPECT_NEAR(d->bearing, std::atan2(-expected.x(), expected.z()), 0.01) << c.id;
  }
  // Left of the optical axis is a positive bearing.
  EXPECT_GT(find(dets, 0)->bearing, 0.0);
  EXPECT_LT(find(dets, 1)->bearing, 0.0);
}

TEST(TagDetector, VerticallyFlippedTagIsNotDecoded) {
  // A glReadPixels image that was not flipped shows every tag mirrored: none may decode.
  TagDetector detector;
  for (const world::Tag& tag : paper_room().tags) {
    RgbdFrame f = grey_frame();
    paint_tag(f, tag.id, 250, 150, 12, /*flip_rows=*/true);
    EXPECT_TRUE(detector.detect(f, kinect(), paper_room()).empty()) << "tag " << tag.id;
  }
}

TEST(TagDetector, HorizontallyMirroredTagIsNotDecoded) {
  TagDetector detector;
  for (const world::Tag& tag : paper_room().tags) {
    RgbdFrame f = grey_frame();
    paint_tag(f, tag.id, 250, 150, 12, false, /*flip_cols=*/true);
    EXPECT_TRUE(detector.detect(f, kinect(), paper_room()).empty()) << "tag " << tag.id;
  }
}

TEST(TagDetector, FramesWithoutTagsGiveNothing) {
  TagDetector detector;
  EXPECT_TRUE(detector.detect(grey_frame(128), kinect(), paper_room()).empty());
  EXPECT_TRUE(detector.detect(grey_frame(0), kinect(), paper_room()).empty());
  EXPECT_TRUE(detector.detect(RgbdFrame{}, kinect(), paper_room()).empty());
}

TEST(TagDetector, IdsThatAreNotTagsOfTheWorldAreDropped) {
  RgbdFrame f = grey_frame();
  paint_tag(f, 42, 200, 150, 10);
  TagDetector detector;
  EXPECT_TRUE(detector.detect(f, kinect(), paper_room()).empty());
  // The same frame in a world that has tag 42 decodes it, so it was dropped, not missed.
  const world::World with42 = world::parse_world(R"(name: t
walls:
  - {name: w, center: [0.0, 0.0], size: [0.2, 4.0], height: 1.0}
tags:
  - {id: 42, on: w, face: -x, offset: 0.0, size: 0.5, z: 0.35}
bounds: {min: [-2.0, -2.0], max: [0.1, 2.0]}
start: {x: -1.0, y: 0.0, yaw: 0.0}
)",
                                                 "with42.yaml");
  const auto dets = detector.detect(f, kinect(), with42);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].id, 42);
  EXPECT_EQ(dets[0].pair, -1);
}

TEST(TagDetector, TagsBeyondMaxDistanceAreDropped) {
  RgbdFrame f = grey_frame();
  paint_tag(f, 5, 300, 200, 3);  // black side 24 px: about 9.8 m away
  TagDetector ranged;
  EXPECT_TRUE(ranged.detect(f, kinect(), paper_room()).empty());
  TagDetector unlimited(DetectorConfig{},
                        {kDefaultMaxHamming, std::numeric_limits<double>::infinity()});
  const auto dets = unlimited.detect(f, kinect(), paper_room());
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_NEAR(dets[0].distance, kinect().intrinsics.fx * 0.4 / 24.0, 0.3);
}

TEST(TagDetector, ReusesItsBuffersAcrossFramesAndSizes) {
  TagDetector detector;
  std::vector<TagDetection> out;
  RgbdFrame big = grey_frame();
  paint_tag(big, 7, 100, 100, 10);
  RgbdFrame small = grey_frame(128, 320, 240);
  paint_tag(small, 9, 50, 40, 8);
  detector.detect(big, kinect(), paper_room(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 7);
  const CameraModel half = CameraModel::from_config(KinectConfig{}, 320, 240);
  detector.detect(small, half, paper_room(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 9);
  detector.detect(big, kinect(), paper_room(), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 7);
}

TEST(TagDetector, DecimationOneFindsTheSameTag) {
  RgbdFrame f = grey_frame();
  paint_tag(f, 16, 300, 220, 6);
  DetectorConfig config;
  config.decimate = 1.0;
  TagDetector detector(config);
  const auto dets = detector.detect(f, kinect(), paper_room());
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].id, 16);
}

TEST(TagDetector, OtherFamiliesAreRejected) {
  DetectorConfig config;
  config.family = "tag25h9";
  EXPECT_THROW(TagDetector{config}, LogicError);
}

TEST(TagDetector, PairsInViewNeedBothTagsOfAPair) {
  TagDetector detector;
  RgbdFrame f = grey_frame();
  paint_tag(f, 0, 60, 150, 10);
  paint_tag(f, 2, 400, 150, 10);  // feature of pair 1, whose target 3 is absent
  const auto dets = detector.detect(f, kinect(), paper_room());
  ASSERT_EQ(dets.size(), 2u);
  EXPECT_TRUE(pairs_in_view(dets, paper_room()).empty());

  paint_tag(f, 1, 230, 250, 10);
  const auto both = detector.detect(f, kinect(), paper_room());
  ASSERT_EQ(both.size(), 3u);
  EXPECT_EQ(pairs_in_view(both, paper_room()), std::vector<int>{0});
}

TEST(TagDetector, PairsInViewListsEveryCompletePairAscending) {
  std::vector<TagDetection> dets(5);
  const int ids[] = {17, 3, 16, 2, 9};
  for (std::size_t i = 0; i < dets.size(); ++i) dets[i].id = ids[i];
  EXPECT_EQ(pairs_in_view(dets, paper_room()), (std::vector<int>{1, 8}));
  EXPECT_TRUE(pairs_in_view({}, paper_room()).empty());
}

}  // namespace
}  // namespace sar::sensors
