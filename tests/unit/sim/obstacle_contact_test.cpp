// ObstacleContact on a bare planar base against one wall: the Hunt-Crossley normal force, its
// damping and clamp, friction against sliding, the stored energy, the per-state record; and the
// bumper arcs and force sum read from a contact set.
#include "engine/sim/obstacle_contact.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "engine/core/pose2.h"
#include "tests/unit/sim/planar_base_fixture.h"

namespace sar::sim {
namespace {

/// A wall 0.2 m thick whose west face is the line x = 0.9, and the base pressed into it.
struct WallBase : test::PlanarBase {
  ContactParams params;
  const ObstacleContact* contact = nullptr;
  WallBase() {
    const std::vector<Rect2> walls{Rect2::make(5.0, 5.0, 0.5, 0.5, 0.0),  // far away
                                   Rect2::make(1.0, 0.0, 0.2, 4.0, 0.0)};
    auto* c = new ObstacleContact(forces, base, walls, params);
    contact = c;
    SimTK::Force::Custom(forces, c);
  }
  /// Starts the base `depth` metres into the wall's west face.
  void press(double depth, double vx = 0.0, double vy = 0.0) {
    start(0.9 - params.radius + depth, 0.3, 0.0, vx, vy);
  }
};

TEST(ObstacleContact, PressesTheBaseOutWithStiffnessTimesDepthToTheOneAndAHalf) {
  WallBase b;
  b.press(0.01);
  const SimTK::SpatialVec f = b.force_on_base();
  const double fn = b.params.stiffness * std::pow(0.01, 1.5);  // 200 N
  EXPECT_NEAR(f[1][0], -fn, 1e-6);
  EXPECT_NEAR(f[1][1], 0.0, 1e-9);
  EXPECT_NEAR(f[0][2], 0.0, 1e-9) << "a normal force through the centre has no torque";

  const ContactSet& set = b.contact->contacts(b.state);
  ASSERT_EQ(set.count, 1);
  const ContactRecord& r = set.contacts[0];
  EXPECT_EQ(r.obstacle, 1);
  EXPECT_NEAR(r.depth, 0.01, 1e-12);
  EXPECT_NEAR(r.nx, -1.0, 1e-12);
  EXPECT_NEAR(r.ny, 0.0, 1e-12);
  EXPECT_NEAR(r.px, 0.9, 1e-12);
  EXPECT_NEAR(r.py, 0.3, 1e-12);
  EXPECT_NEAR(r.normal_force, fn, 1e-6);
  const SimTK::Vec2 total = total_contact_force(set);
  EXPECT_NEAR(total[0], f[1][0], 1e-9);
  EXPECT_NEAR(total[1], f[1][1], 1e-9);
}

TEST(ObstacleContact, ApproachingStiffensAndSeparatingFastNeverPulls) {
  WallBase b;
  const double fn = b.params.stiffness * std::pow(0.01, 1.5);
  b.press(0.01, 0.2);  // moving into the wall at 0.2 m/s
  EXPECT_NEAR(b.force_on_base()[1][0], -fn * (1.0 + 1.5 * b.params.dissipation * 0.2), 1e-6);
  b.press(0.01, -1.0);  // leaving at 1 m/s: 1 + 1.5 c d' = -0.5 < 0, clamped
  EXPECT_NEAR(b.force_on_base()[1][0], 0.0, 1e-12);
  EXPECT_EQ(b.contact->contacts(b.state).count, 1);
}

TEST(ObstacleContact, FrictionOpposesSlidingAlongTheWallAndTurnsTheBase) {
  WallBase b;
  b.press(0.01, 0.0, 0.5);  // sliding north along the wall, far above the slip speed
  const SimTK::SpatialVec f = b.force_on_base();
  const double fn = b.params.stiffness * std::pow(0.01, 1.5);
  const double vt = 0.5, reg = std::sqrt(vt * vt + b.params.slip_speed * b.params.slip_speed);
  EXPECT_NEAR(f[1][1], -b.params.friction * fn * vt / reg, 1e-6);
  EXPECT_LT(f[1][1], -0.99 * b.params.friction * fn);
  // Applied at the contact point, east of the centre: a southward push there turns the base
  // clockwise (negative about z), arm (r - d) times the force.
  EXPECT_NEAR(f[0][2], (b.params.radius - 0.01) * f[1][1], 1e-6);
}

TEST(ObstacleContact, FarFromEveryObstacleThereIsNoContact) {
  WallBase b;
  b.start(-1.0, 0.0, 0.0, 0.3, 0.0);
  const SimTK::SpatialVec f = b.force_on_base();
  EXPECT_EQ(f[1].norm(), 0.0);
  EXPECT_EQ(f[0].norm(), 0.0);
  EXPECT_EQ(b.contact->contacts(b.state).count, 0);
  EXPECT_EQ(b.system.calcPotentialEnergy(b.state), 0.0);
}

TEST(ObstacleContact, StoresTheIntegralOfTheElasticForceAsEnergy) {
  WallBase b;
  b.press(0.02);
  b.system.realize(b.state, SimTK::Stage::Dynamics);
  // E = integral of k x^1.5 dx = 0.4 k d^2.5.
  const double expected = 0.4 * b.params.stiffness * std::pow(0.02, 2.5);
  EXPECT_NEAR(b.system.calcPotentialEnergy(b.state), expected, 1e-9);
}

TEST(ObstacleContact, ABaseLeftInTheWallIsPushedOut) {
  WallBase b;
  b.press(0.02);
  b.run(0.5);
  EXPECT_LT(b.base.getBodyOriginLocation(b.state)[0], 0.9 - b.params.radius + 1e-4);
  EXPECT_EQ(b.contact->contacts(b.state).count, 0);
}

/// A contact set of one contact at the given direction phi (world) from the base centre.
ContactSet one_contact(double phi, double normal_force) {
  ContactSet s;
  s.count = 1;
  s.contacts[0].nx = -std::cos(phi);  // the normal points from the contact to the centre
  s.contacts[0].ny = -std::sin(phi);
  s.contacts[0].normal_force = normal_force;
  s.contacts[0].fx = normal_force * s.contacts[0].nx;
  s.contacts[0].fy = normal_force * s.contacts[0].ny;
  return s;
}

double deg(double d) { return d * kPi / 180.0; }

TEST(ObstacleContact, BumperArcsAreFrontWithinThirtyDegreesThenLeftAndRightToOneHundredTen) {
  const double yaw = deg(40);  // directions relative to the heading
  struct Case {
    double phi;
    bool left, front, right;
  };
  for (const Case& c :
       {Case{0, false, true, false}, Case{29, false, true, false}, Case{-29, false, true, false},
        Case{31, true, false, false}, Case{109, true, false, false}, Case{-31, false, false, true},
        Case{-109, false, false, true}, Case{111, false, false, false},
        Case{180, false, false, false}, Case{-111, false, false, false}}) {
    const Bumps b = bumps_from_contacts(one_contact(yaw + deg(c.phi), 10.0), yaw, 1.0);
    EXPECT_EQ(b.left, c.left) << c.phi << " deg";
    EXPECT_EQ(b.front, c.front) << c.phi << " deg";
    EXPECT_EQ(b.right, c.right) << c.phi << " deg";
  }
}

TEST(ObstacleContact, AnArcIsPressedOnlyWhenItsSummedForceExceedsTheThreshold) {
  EXPECT_FALSE(bumps_from_contacts(one_contact(0.0, 1.0), 0.0, 1.0).front);
  EXPECT_TRUE(bumps_from_contacts(one_contact(0.0, 1.01), 0.0, 1.0).front);
  ContactSet two = one_contact(deg(5), 0.6);
  two.contacts[1] = one_contact(deg(-5), 0.6).contacts[0];
  two.count = 2;
  EXPECT_TRUE(bumps_from_contacts(two, 0.0, 1.0).front) << "0.6 + 0.6 N on the front arc";
  const SimTK::Vec2 f = total_contact_force(two);
  EXPECT_NEAR(f[0], -1.2 * std::cos(deg(5)), 1e-12);
  EXPECT_NEAR(f[1], 0.0, 1e-12);
}

}  // namespace
}  // namespace sar::sim
