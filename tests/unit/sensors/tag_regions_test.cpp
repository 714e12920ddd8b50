// tag_regions: the regions of a frame the detector searches hold every tag that faces the
// camera within range and is not hidden behind a tall obstacle, padded and on the decimation
// grid; a frame with no such tag has none.
#include "engine/sensors/tag_regions.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"
#include "tests/support/paper_room.h"

namespace sar::sensors {
namespace {

using ::sar::test::paper_room;

/// A base 2 m in front of tag `t`, looking at it.
Pose2 facing(const world::Tag& t, double distance) {
  const double x = t.center.x() + distance * t.normal.x(),
               y = t.center.y() + distance * t.normal.y();
  return {x, y, std::atan2(-t.normal.y(), -t.normal.x())};
}

bool holds(const PixelRect& r, const Eigen::Vector2d& p) {
  return p.x() >= r.x0 && p.x() < r.x1 && p.y() >= r.y0 && p.y() < r.y1;
}

TEST(TagRegions, ATagInFrontLiesInsideOneAlignedRegion) {
  const world::World& w = paper_room();
  const CameraModel camera;
  const world::Tag& tag = w.tags.front();
  const Pose2 base = facing(tag, 2.0);
  TagRegions out;
  tag_regions(camera, base, w, {}, out);
  ASSERT_FALSE(out.full_frame);
  ASSERT_FALSE(out.regions.empty());
  bool inside = false;
  for (const PixelRect& r : out.regions) {
    EXPECT_EQ(r.x0 % 8, 0);
    EXPECT_EQ(r.y0 % 8, 0);
    EXPECT_GE(r.x0, 0);
    EXPECT_LE(r.x1, camera.intrinsics.width);
    EXPECT_LE(r.y1, camera.intrinsics.height);
    bool all = true;
    for (const Eigen::Vector3d& c : tag.corners()) all = all && holds(r, *camera.project(base, c));
    inside = inside || all;
  }
  EXPECT_TRUE(inside) << "no region holds the tag's four corners";
  for (std::size_t i = 0; i < out.regions.size(); ++i)
    for (std::size_t k = i + 1; k < out.regions.size(); ++k)
      EXPECT_FALSE(out.regions[i].overlaps(out.regions[k])) << "regions overlap";
}

TEST(TagRegions, NoRegionForATagBehindTheCameraOrOutOfRange) {
  const world::World& w = paper_room();
  const CameraModel camera;
  const world::Tag& tag = w.tags.front();
  TagRegions out;
  // Turned away from the tag, 2 m in front of it: it is behind the camera.
  Pose2 away = facing(tag, 2.0);
  away.yaw += 3.14159;
  tag_regions(camera, away, w, {}, out);
  for (const PixelRect& r : out.regions)
    for (const Eigen::Vector3d& c : tag.corners()) {
      const auto p = camera.project(away, c);
      EXPECT_FALSE(p && holds(r, *p));
    }
  // A range of 0.5 m leaves no tag in range of a base 2 m away.
  TagRegionParams near;
  near.max_distance = 0.5;
  near.range_margin = 0.0;
  tag_regions(camera, facing(tag, 2.0), w, near, out);
  EXPECT_FALSE(out.full_frame);
  EXPECT_TRUE(out.regions.empty());
}

TEST(TagRegions, ATagAcrossTheCameraPlaneIsBoxedByItsPartInFront) {
  const world::World& w = paper_room();
  const CameraModel camera;
  const world::Tag& tag = w.tags.front();
  // The optical centre beside the tag's plane, 5 cm out and level with it, turned until the tag
  // crosses the frame's edge: some corners in front of the camera plane, some behind.
  for (const double turn : {1.2, 1.35, 1.5707963267948966}) {
    Pose2 beside = facing(tag, 0.05 + 0.087);
    beside.yaw += turn;
    TagRegions out;
    tag_regions(camera, beside, w, {}, out);
    const Eigen::Isometry3d to_optical = camera.world_from_optical(beside).inverse();
    const auto c = tag.corners();
    int front = 0, seen = 0;
    for (const auto& k : c) front += (to_optical * k).z() > 0.02;
    ASSERT_GT(front, 0) << turn;
    ASSERT_LT(front, 4) << turn;
    // Every point of the tag that the camera sees lies in a region.
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 20; ++j) {
        const Eigen::Vector3d top = c[0] + (c[1] - c[0]) * (i / 20.0);
        const Eigen::Vector3d bottom = c[3] + (c[2] - c[3]) * (i / 20.0);
        const Eigen::Vector3d point = top + (bottom - top) * (j / 20.0);
        const auto px = camera.project(beside, point);
        if (!px || px->x() < 0 || px->y() < 0 || px->x() >= camera.intrinsics.width ||
            px->y() >= camera.intrinsics.height)
          continue;
        ++seen;
        if (out.full_frame) continue;
        bool inside = false;
        for (const PixelRect& r : out.regions) inside = inside || holds(r, *px);
        EXPECT_TRUE(inside) << "turn " << turn << ", point " << i << ", " << j;
      }
    EXPECT_GT(seen, 0) << turn;
    // Turned along the wall, the part in front is a sliver at the frame's edge, not the frame.
    if (turn == 1.5707963267948966) {
      ASSERT_FALSE(out.full_frame);
      ASSERT_EQ(out.regions.size(), 1u);
      EXPECT_LT(out.regions[0].area(), camera.intrinsics.width * camera.intrinsics.height / 2);
    }
    std::printf("turn %.2f: %s\n", turn, out.full_frame ? "whole frame" : "regions");
  }
}

/// A 10 x 10 m room with one tag, mid north wall at (0, 5) facing -y, and a 1 m wide box of the
/// given height at (x, 3) between it and a camera south of it.
world::World room_with_box(double box_x, double box_height) {
  char yaml[1024];
  std::snprintf(yaml, sizeof yaml, R"(name: box_room
walls:
  - {name: north, center: [0.0, 5.1], size: [10.4, 0.2], height: 1.0}
  - {name: south, center: [0.0, -5.1], size: [10.4, 0.2], height: 1.0}
  - {name: east, center: [5.1, 0.0], size: [0.2, 10.4], height: 1.0}
  - {name: west, center: [-5.1, 0.0], size: [0.2, 10.4], height: 1.0}
boxes:
  - {name: box, center: [%.3f, 3.0], size: [1.0, 0.2], height: %.3f}
tag_size: 0.5
tag_z: 0.35
tags:
  - {id: 0, on: north, face: -y, offset: 0.0}
start: {x: 0.0, y: -4.0, yaw: 1.5708}
)",
                box_x, box_height);
  return world::parse_world(yaml, "box_room.yaml");
}

TEST(TagRegions, NoRegionForATagHiddenWhollyBehindATallObstacle) {
  const CameraModel camera;
  const Pose2 south{0.0, 1.0, 1.5707963267948966};  // 4 m from the tag, looking at it
  TagRegions out;
  // The box, 1 m tall (above the camera and the tag), hides every ray to the tag: no region.
  tag_regions(camera, south, room_with_box(0.0, 1.0), {}, out);
  EXPECT_FALSE(out.full_frame);
  EXPECT_TRUE(out.regions.empty());
  // A box lower than the camera hides nothing above it: the tag keeps its region.
  tag_regions(camera, south, room_with_box(0.0, 0.2), {}, out);
  EXPECT_EQ(out.regions.size(), 1u);
  // A box that hides only part of the tag (its right end sticks out): kept.
  tag_regions(camera, south, room_with_box(0.5, 1.0), {}, out);
  EXPECT_EQ(out.regions.size(), 1u);
  // Nothing in the way: kept.
  tag_regions(camera, south, room_with_box(3.0, 1.0), {}, out);
  EXPECT_EQ(out.regions.size(), 1u);
}

}  // namespace
}  // namespace sar::sensors
