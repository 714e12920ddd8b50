// Geometry of the World data model: obstacle footprints and faces, tag corners, look-ups.
#include "engine/world/world.h"

#include <cmath>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

namespace sar::world {
namespace {

constexpr double kEps = 1e-12;

void expect_near(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double eps = kEps) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
}

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eps = kEps) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
  EXPECT_NEAR(a.z(), b.z(), eps);
}

Obstacle box(Eigen::Vector2d center, Eigen::Vector2d size, double yaw = 0.0) {
  Obstacle o;
  o.center = center;
  o.size = size;
  o.yaw = yaw;
  return o;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

TEST(Obstacle, CornersRunCounterClockwiseFromTheLocalMinimum) {
  const auto c = box({1.0, 2.0}, {4.0, 2.0}).corners();
  expect_near(c[0], {-1.0, 1.0});
  expect_near(c[1], {3.0, 1.0});
  expect_near(c[2], {3.0, 3.0});
  expect_near(c[3], {-1.0, 3.0});
}

TEST(Obstacle, CornersHonourYawAndStayCounterClockwise) {
  const auto c = box({0.0, 0.0}, {4.0, 2.0}, std::numbers::pi / 2).corners();
  expect_near(c[0], {1.0, -2.0});
  expect_near(c[2], {-1.0, 2.0});
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_GT(cross(c[(i + 1) % 4] - c[i], c[(i + 2) % 4] - c[(i + 1) % 4]), 0.0);
}

TEST(Obstacle, ContainsInteriorPointsButNotItsBorder) {
  const Obstacle o = box({0.0, 0.0}, {2.0, 2.0});
  EXPECT_TRUE(o.contains({0.0, 0.0}));
  EXPECT_TRUE(o.contains({0.99, -0.99}));
  EXPECT_FALSE(o.contains({1.0, 0.0}));
  EXPECT_FALSE(o.contains({1.01, 0.0}));
}

TEST(Obstacle, MarginGrowsTheFootprintByADisc) {
  const Obstacle o = box({0.0, 0.0}, {2.0, 2.0});
  EXPECT_TRUE(o.contains({1.15, 0.0}, 0.176));
  EXPECT_FALSE(o.contains({1.2, 0.0}, 0.176));
  // Diagonally off a corner the grown footprint is round, not square.
  EXPECT_FALSE(o.contains({1.15, 1.15}, 0.176));
  EXPECT_TRUE(o.contains({1.1, 1.1}, 0.176));
}

TEST(Obstacle, ContainsHonoursYaw) {
  const Obstacle o = box({0.0, 0.0}, {4.0, 0.2}, std::numbers::pi / 2);
  EXPECT_TRUE(o.contains({0.0, 1.9}));
  EXPECT_FALSE(o.contains({1.9, 0.0}));
}

TEST(Obstacle, FacesSitOnTheFootprintWithOutwardNormals) {
  const Obstacle o = box({1.0, 1.0}, {4.0, 2.0});
  const FaceFrame px = o.face(Face::PosX), ny = o.face(Face::NegY);
  expect_near(px.center, {3.0, 1.0});
  expect_near(px.normal, {1.0, 0.0});
  EXPECT_DOUBLE_EQ(px.half_width, 1.0);
  expect_near(ny.center, {1.0, 0.0});
  expect_near(ny.normal, {0.0, -1.0});
  EXPECT_DOUBLE_EQ(ny.half_width, 2.0);
}

TEST(Obstacle, FaceRightPointsRightForAViewerFacingTheFace) {
  const Obstacle o = box({0.0, 0.0}, {2.0, 2.0}, 0.3);
  for (const Face f : {Face::PosX, Face::NegX, Face::PosY, Face::NegY}) {
    const FaceFrame fr = o.face(f);
    expect_near(fr.right, {-fr.normal.y(), fr.normal.x()});
    // Looking along -normal, right is clockwise of the viewing direction.
    EXPECT_LT(cross(-fr.normal, fr.right), 0.0) << face_name(f);
    EXPECT_NEAR(fr.normal.norm(), 1.0, kEps);
  }
  // A viewer south of the -y face, looking north at it, has east (+x) on the right.
  expect_near(box({0.0, 0.0}, {2.0, 2.0}).face(Face::NegY).right, {1.0, 0.0});
}

TEST(Obstacle, FacesRotateWithYaw) {
  const Obstacle o = box({0.0, 0.0}, {4.0, 2.0}, std::numbers::pi / 2);
  const FaceFrame px = o.face(Face::PosX);
  expect_near(px.normal, {0.0, 1.0});
  expect_near(px.center, {0.0, 2.0});
  EXPECT_DOUBLE_EQ(px.half_width, 1.0);
}

TEST(Tag, CornersAreTopLeftTopRightBottomRightBottomLeftSeenFromTheFront) {
  Tag t;
  t.size = 0.5;
  t.center = {0.0, 4.999, 0.35};
  t.normal = {0.0, -1.0};
  t.right = {1.0, 0.0};
  const auto c = t.corners();
  expect_near(c[0], {-0.25, 4.999, 0.6});
  expect_near(c[1], {0.25, 4.999, 0.6});
  expect_near(c[2], {0.25, 4.999, 0.1});
  expect_near(c[3], {-0.25, 4.999, 0.1});
  EXPECT_DOUBLE_EQ(t.black_size(), 0.4);
}

TEST(World, FindsTagsByIdAndCountsValidPairs) {
  World w;
  Tag a, b;
  a.id = 3;
  b.id = 8;
  w.tags = {a, b};
  w.pairs = {{3, 8, true}, {1, 2, false}, {4, 5, true}};
  ASSERT_NE(w.find_tag(8), nullptr);
  EXPECT_EQ(w.find_tag(8)->id, 8);
  EXPECT_EQ(w.find_tag(5), nullptr);
  EXPECT_EQ(w.valid_pair_count(), 2);
}

TEST(TagKind, IsFixedByTheIdRangeInEveryWorld) {
  for (const int id : {0, 19, 99, 260, 299, 400, 586}) EXPECT_EQ(tag_kind(id), TagKind::PairTag);
  for (const int id : {300, 342, 399}) EXPECT_EQ(tag_kind(id), TagKind::Victim);
  const std::pair<int, int> classes[] = {{100, 0}, {139, 0}, {140, 1}, {179, 1},
                                         {180, 2}, {219, 2}, {220, 3}, {259, 3}};
  for (const auto& [id, c] : classes) {
    EXPECT_EQ(tag_kind(id), TagKind::Feature) << id;
    EXPECT_EQ(feature_class_of(id), c) << id;
  }
  EXPECT_EQ(feature_class_of(99), -1);
  EXPECT_EQ(feature_class_of(300), -1);
  // Two classes predict a victim, two are decoys.
  int predictive = 0;
  for (const FeatureClass& c : kFeatureClasses) predictive += c.predictive ? 1 : 0;
  EXPECT_EQ(predictive, 2);
  EXPECT_STREQ(kFeatureClasses[0].name, "blood");
}

TEST(World, CountsTheVictimTagsNearATagOnTheFloorPlane) {
  World w;
  Tag f, v1, v2, p;
  f.id = 100;
  f.kind = TagKind::Feature;
  f.center = {0.0, 0.0, 0.35};
  v1.id = 300;
  v1.kind = TagKind::Victim;
  v1.center = {1.5, 0.0, 0.12};  // the height does not count
  v2.id = 301;
  v2.kind = TagKind::Victim;
  v2.center = {2.0, 1.0, 0.12};
  p.id = 3;  // a pair tag is no victim however near
  p.center = {0.1, 0.0, 0.35};
  w.tags = {f, v1, v2, p};
  EXPECT_TRUE(w.has_victim_tags());
  EXPECT_EQ(w.victims_near(w.tags[0], 2.0), 1);
  EXPECT_EQ(w.victims_near(w.tags[0], 2.3), 2);
  EXPECT_EQ(w.victims_near(w.tags[1], 0.5), 0);  // not itself
  w.tags.erase(w.tags.begin() + 1, w.tags.begin() + 3);
  EXPECT_FALSE(w.has_victim_tags());
}

TEST(World, BlockedWhenInsideAnyGrownObstacle) {
  World w;
  w.obstacles = {box({0.0, 0.0}, {2.0, 2.0}), box({5.0, 0.0}, {0.2, 10.0})};
  EXPECT_TRUE(w.blocked({0.5, 0.5}));
  EXPECT_TRUE(w.blocked({4.85, 3.0}, 0.1));
  EXPECT_FALSE(w.blocked({3.0, 3.0}, 0.176));
}

TEST(World, NamesFacesAndRoles) {
  EXPECT_STREQ(face_name(Face::PosX), "+x");
  EXPECT_STREQ(face_name(Face::NegX), "-x");
  EXPECT_STREQ(face_name(Face::PosY), "+y");
  EXPECT_STREQ(face_name(Face::NegY), "-y");
  EXPECT_STREQ(role_name(TagRole::Feature), "feature");
  EXPECT_STREQ(role_name(TagRole::Target), "target");
}

}  // namespace
}  // namespace sar::world
