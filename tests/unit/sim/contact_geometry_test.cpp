// Disc-rectangle overlap (the base against a wall or box footprint) and the bumper arcs that
// the resulting contacts press.
#include "engine/sim/contact_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/core/pose2.h"
#include "engine/sim/obstacle_contact.h"

namespace sar::sim {
namespace {

constexpr double kEps = 1e-12;

TEST(ContactGeometry, DiscClearOfTheRectangleHasNoContact) {
  const Rect2 wall = Rect2::make(0.0, 0.0, 2.0, 1.0, 0.0);
  EXPECT_FALSE(disc_rect_penetration(wall, 1.3, 0.0, 0.3).hit);    // just touching a face
  EXPECT_FALSE(disc_rect_penetration(wall, 5.0, 5.0, 0.3).hit);    // far away
  EXPECT_FALSE(disc_rect_penetration(wall, 1.25, 0.75, 0.3).hit);  // off the rounded corner
}

TEST(ContactGeometry, FaceContactPushesAlongTheFaceNormal) {
  const Rect2 wall = Rect2::make(0.0, 0.0, 2.0, 1.0, 0.0);
  const Penetration p = disc_rect_penetration(wall, 1.25, 0.2, 0.3);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.depth, 0.05, kEps);
  EXPECT_NEAR(p.nx, 1.0, kEps);
  EXPECT_NEAR(p.ny, 0.0, kEps);
  EXPECT_NEAR(p.px, 1.0, kEps);
  EXPECT_NEAR(p.py, 0.2, kEps);
}

TEST(ContactGeometry, CornerContactPushesAwayFromTheCorner) {
  const Rect2 box = Rect2::make(0.0, 0.0, 2.0, 2.0, 0.0);
  const double d = 0.25 / std::sqrt(2.0);  // centre 0.25 m from the corner, diagonally
  const Penetration p = disc_rect_penetration(box, 1.0 + d, 1.0 + d, 0.3);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.depth, 0.05, 1e-12);
  EXPECT_NEAR(p.nx, std::sqrt(0.5), kEps);
  EXPECT_NEAR(p.ny, std::sqrt(0.5), kEps);
  EXPECT_NEAR(p.px, 1.0, kEps);
  EXPECT_NEAR(p.py, 1.0, kEps);
}

TEST(ContactGeometry, CentreInsideLeavesThroughTheNearestFace) {
  const Rect2 wall = Rect2::make(0.0, 0.0, 4.0, 0.2, 0.0);
  const Penetration p = disc_rect_penetration(wall, 0.5, -0.05, 0.176);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.ny, -1.0, kEps);
  EXPECT_NEAR(p.depth, 0.176 + 0.05, kEps);
  EXPECT_NEAR(p.py, -0.1, kEps);
}

TEST(ContactGeometry, RotatedRectangleIsHandledInItsOwnFrame) {
  // A 2 x 0.2 wall turned 90 deg: its long side runs along y, its faces at x = +-0.1.
  const Rect2 wall = Rect2::make(1.0, 1.0, 2.0, 0.2, kPi / 2);
  const Penetration p = disc_rect_penetration(wall, 0.8, 1.5, 0.15);
  ASSERT_TRUE(p.hit);
  EXPECT_NEAR(p.depth, 0.05, 1e-12);
  EXPECT_NEAR(p.nx, -1.0, 1e-12);
  EXPECT_NEAR(p.ny, 0.0, 1e-12);
  EXPECT_NEAR(p.px, 0.9, 1e-12);
  EXPECT_NEAR(p.py, 1.5, 1e-12);
}

ContactSet one_contact(double bearing, double normal_force) {
  // A contact at `bearing` from the base centre: the normal points back at the centre.
  ContactSet set;
  set.count = 1;
  set.contacts[0].nx = -std::cos(bearing);
  set.contacts[0].ny = -std::sin(bearing);
  set.contacts[0].normal_force = normal_force;
  return set;
}

TEST(BumperArcs, BearingRelativeToTheHeadingPicksTheArc) {
  const double deg = kPi / 180.0;
  const double yaw = 100.0 * deg;
  const auto pressed = [&](double relative) {
    return bumps_from_contacts(one_contact(yaw + relative * deg, 10.0), yaw, 2.0);
  };
  EXPECT_TRUE(pressed(0.0).front);
  EXPECT_TRUE(pressed(29.0).front);
  EXPECT_TRUE(pressed(-29.0).front);
  EXPECT_TRUE(pressed(31.0).left);
  EXPECT_TRUE(pressed(109.0).left);
  EXPECT_TRUE(pressed(-31.0).right);
  EXPECT_TRUE(pressed(-109.0).right);
  EXPECT_FALSE(pressed(111.0).any());  // the rear has no bumper
  EXPECT_FALSE(pressed(180.0).any());
  EXPECT_FALSE(pressed(-111.0).any());
}

TEST(BumperArcs, AContactPressesOnlyAboveTheThreshold) {
  EXPECT_FALSE(bumps_from_contacts(one_contact(0.0, 1.9), 0.0, 2.0).any());
  EXPECT_TRUE(bumps_from_contacts(one_contact(0.0, 2.1), 0.0, 2.0).front);
}

}  // namespace
}  // namespace sar::sim
