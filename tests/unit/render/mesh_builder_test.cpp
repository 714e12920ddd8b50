// MeshBuilder (CPU only): boxes are closed with outward normals and counter-clockwise faces,
// quads carry their uv and layer, cylinders lie on their radius.
#include "render/mesh_builder.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace sar::render {
namespace {

Eigen::Vector3d pos(const Vertex& v) { return {v.position[0], v.position[1], v.position[2]}; }
Eigen::Vector3d nrm(const Vertex& v) { return {v.normal[0], v.normal[1], v.normal[2]}; }

TEST(MeshBuilder, ABoxIsTwelveOutwardCounterClockwiseTrianglesOnItsFaces) {
  MeshBuilder m;
  const Eigen::Vector3d c(1.0, -2.0, 0.5), half(0.5, 0.25, 0.5);
  m.box(c, half, 0.3, Eigen::Vector3f(0.2f, 0.4f, 0.6f));
  const auto& v = m.vertices();
  ASSERT_EQ(v.size(), 36u);
  for (std::size_t t = 0; t < v.size(); t += 3) {
    const Eigen::Vector3d a = pos(v[t]), b = pos(v[t + 1]), d = pos(v[t + 2]);
    const Eigen::Vector3d n = nrm(v[t]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    // Outward: from the centre to the face; counter-clockwise seen from outside.
    EXPECT_GT(n.dot((a + b + d) / 3.0 - c), 0.0) << "triangle " << t / 3;
    EXPECT_GT((b - a).cross(d - a).dot(n), 0.0) << "triangle " << t / 3;
    for (const Vertex* p : {&v[t], &v[t + 1], &v[t + 2]}) {
      EXPECT_EQ(p->layer, MeshBuilder::kPlain);
      EXPECT_EQ(p->color[1], 0.4f);
      EXPECT_NEAR(pos(*p).z(), c.z() + (pos(*p).z() > c.z() ? 0.5 : -0.5), 1e-6);
    }
  }
}

TEST(MeshBuilder, AQuadMapsItsTopLeftCornerToUvZeroAndKeepsItsLayer) {
  MeshBuilder m;
  const std::array<Eigen::Vector3d, 4> corners{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1),
                                               Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 0)};
  m.quad(corners, Eigen::Vector3f::Ones(), 3.0f);
  ASSERT_EQ(m.vertices().size(), 6u);
  for (const Vertex& v : m.vertices()) {
    EXPECT_EQ(v.layer, 3.0f);
    // u runs along the top edge (+x), v down (-z).
    EXPECT_NEAR(v.uv[0], v.position[0], 1e-6);
    EXPECT_NEAR(v.uv[1], 1.0f - v.position[2], 1e-6);
    EXPECT_NEAR(nrm(v).y(), -1.0, 1e-6) << "the front faces -y, the viewer's side";
  }
}

TEST(MeshBuilder, ACylinderHasItsWallOnTheRadiusBetweenItsCaps) {
  MeshBuilder m;
  m.cylinder(2.0, 3.0, 0.1, 0.6, 0.25, 16, Eigen::Vector3f::Zero());
  ASSERT_FALSE(m.vertices().empty());
  for (const Vertex& v : m.vertices()) {
    const Eigen::Vector3d p = pos(v);
    const double r = std::hypot(p.x() - 2.0, p.y() - 3.0);
    EXPECT_TRUE(std::abs(r - 0.25) < 1e-6 || r < 1e-6) << "r = " << r;
    EXPECT_TRUE(std::abs(p.z() - 0.1) < 1e-6 || std::abs(p.z() - 0.6) < 1e-6) << p.z();
  }
}

}  // namespace
}  // namespace sar::render
