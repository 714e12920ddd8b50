// Exact 2D ray casting against the obstacles of the paper room and of hand-built worlds.
#include "engine/world/ray_cast.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace sar::world {
namespace {

constexpr double kEps = 1e-9;
constexpr double kPi = std::numbers::pi;

const World& paper_room() {
  static const World w = load_world(std::string(SAR_SOURCE_DIR) + "/assets/worlds/paper_room.yaml");
  return w;
}

int obstacle_index(const World& w, const std::string& name) {
  for (std::size_t i = 0; i < w.obstacles.size(); ++i)
    if (w.obstacles[i].name == name) return static_cast<int>(i);
  return -1;
}

Eigen::Vector2d dir(double angle) { return {std::cos(angle), std::sin(angle)}; }

World one_box(Eigen::Vector2d center, Eigen::Vector2d size, double yaw) {
  World w;
  Obstacle o;
  o.name = "b";
  o.center = center;
  o.size = size;
  o.yaw = yaw;
  w.obstacles.push_back(o);
  return w;
}

TEST(RayCast, RaysTowardEachWallStopAtItsInnerFace) {
  const World& w = paper_room();
  struct Case {
    Eigen::Vector2d origin;
    double angle;
    const char* wall;
    double expected;
  };
  const Case cases[] = {
      {{3.0, 0.0}, 0.0, "east", 2.0},      {{-3.0, 0.0}, kPi, "west", 2.0},
      {{0.0, 3.0}, kPi / 2, "north", 2.0}, {{0.0, -3.0}, -kPi / 2, "south", 2.0},
      {{2.0, -4.0}, 0.0, "east", 3.0},     {{-4.5, 2.5}, kPi / 2, "north", 2.5},
  };
  for (const Case& c : cases) {
    const auto hit = cast_ray(w, c.origin, dir(c.angle), 20.0);
    ASSERT_TRUE(hit) << c.wall;
    EXPECT_NEAR(hit->distance, c.expected, kEps) << c.wall;
    EXPECT_EQ(hit->obstacle, obstacle_index(w, c.wall)) << c.wall;
  }
}

TEST(RayCast, DiagonalRayHitsTheWallAtTheExactSlantDistance) {
  // From (2, -4) at 30 degrees the east face x = 5 is 3 / cos 30 away; y stays inside the room.
  const auto hit = cast_ray(paper_room(), {2.0, -4.0}, dir(kPi / 6), 20.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 3.0 / std::cos(kPi / 6), kEps);
  EXPECT_EQ(hit->obstacle, obstacle_index(paper_room(), "east"));
}

TEST(RayCast, CentralBoxShadowsTheWallBehindIt) {
  const World& w = paper_room();
  const auto hit = cast_ray(w, {-4.0, 0.5}, dir(0.0), 20.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 3.0, kEps);  // box face x = -1
  EXPECT_EQ(hit->obstacle, obstacle_index(w, "centre_box"));
  // Just past the box's corner the ray reaches the east wall.
  const auto past = cast_ray(w, {-4.0, 1.001}, dir(0.0), 20.0);
  ASSERT_TRUE(past);
  EXPECT_EQ(past->obstacle, obstacle_index(w, "east"));
  EXPECT_NEAR(past->distance, 9.0, kEps);
}

TEST(RayCast, OriginInsideAnObstacleHitsAtDistanceZero) {
  const auto hit = cast_ray(paper_room(), {0.0, 0.0}, dir(0.3), 20.0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 0.0);
  EXPECT_EQ(hit->obstacle, obstacle_index(paper_room(), "centre_box"));
}

TEST(RayCast, OriginOnAFaceHitsWhenPointingInAndPassesWhenPointingOut) {
  const World w = one_box({0.0, 0.0}, {2.0, 2.0}, 0.0);
  const auto in = cast_ray(w, {1.0, 0.0}, dir(kPi), 5.0);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->distance, 0.0);
  EXPECT_FALSE(cast_ray(w, {1.0, 0.0}, dir(0.0), 5.0));
}

TEST(RayCast, RotatedObstacleIsHitOnItsTiltedFace) {
  // A 2 x 2 box turned 45 degrees: its corner points at -x, at x = -sqrt(2).
  const World w = one_box({0.0, 0.0}, {2.0, 2.0}, kPi / 4);
  const auto corner = cast_ray(w, {-5.0, 0.0}, dir(0.0), 10.0);
  ASSERT_TRUE(corner);
  EXPECT_NEAR(corner->distance, 5.0 - std::sqrt(2.0), kEps);
  // Off-centre by 0.5 the face x + y = -sqrt(2) is crossed at x = -sqrt(2) + 0.5.
  const auto face = cast_ray(w, {-5.0, 0.5}, dir(0.0), 10.0);
  ASSERT_TRUE(face);
  EXPECT_NEAR(face->distance, 5.0 - std::sqrt(2.0) + 0.5, kEps);
  // Beyond the rotated corner's reach (|y| > sqrt 2) it misses.
  EXPECT_FALSE(cast_ray(w, {-5.0, 1.5}, dir(0.0), 10.0));
}

TEST(RayCast, HitBeyondMaxRangeIsAMiss) {
  EXPECT_FALSE(cast_ray(paper_room(), {3.0, 0.0}, dir(0.0), 1.999));
  const auto at_range = cast_ray(paper_room(), {3.0, 0.0}, dir(0.0), 2.0);
  ASSERT_TRUE(at_range);
  EXPECT_NEAR(at_range->distance, 2.0, kEps);
}

TEST(RayCast, RayAwayFromEveryObstacleMisses) {
  const World w = one_box({0.0, 0.0}, {1.0, 1.0}, 0.3);
  EXPECT_FALSE(cast_ray(w, {3.0, 0.0}, dir(0.0), 100.0));
  EXPECT_FALSE(cast_ray(w, {3.0, 3.0}, dir(kPi / 2), 100.0));
}

TEST(RayCast, PrecomputedCasterAgreesWithTheFreeFunction) {
  World w = paper_room();
  Obstacle tilted;
  tilted.name = "tilted";
  tilted.center = {3.0, 3.0};
  tilted.size = {1.0, 0.3};
  tilted.yaw = 0.7;
  w.obstacles.push_back(tilted);
  const RayCaster caster(w);
  for (int i = 0; i < 360; ++i) {
    const Eigen::Vector2d o{-4.0 + 0.01 * i, -3.0 + 0.015 * i};
    const Eigen::Vector2d d = dir(i * kPi / 180.0);
    const auto a = cast_ray(w, o, d, 5.0);
    const auto b = caster.cast(o, d, 5.0);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (!a) continue;
    EXPECT_NEAR(a->distance, b->distance, 1e-12) << i;
    EXPECT_EQ(a->obstacle, b->obstacle) << i;
  }
}

}  // namespace
}  // namespace sar::world
