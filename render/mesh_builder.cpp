#include "render/mesh_builder.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace sar::render {

void MeshBuilder::triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                           const Eigen::Vector3f& color, float layer, const Eigen::Vector2f& ta,
                           const Eigen::Vector2f& tb, const Eigen::Vector2f& tc) {
  const Eigen::Vector3d* p[3] = {&a, &b, &c};
  const Eigen::Vector2f* t[3] = {&ta, &tb, &tc};
  for (int i = 0; i < 3; ++i) {
    Vertex v{};
    for (int k = 0; k < 3; ++k) {
      v.position[k] = static_cast<float>((*p[i])[k]);
      v.normal[k] = static_cast<float>(n[k]);
      v.color[k] = color[k];
    }
    v.uv[0] = t[i]->x();
    v.uv[1] = t[i]->y();
    v.layer = layer;
    vertices_.push_back(v);
  }
}

void MeshBuilder::quad(const std::array<Eigen::Vector3d, 4>& c, const Eigen::Vector3f& color,
                       float layer) {
  const Eigen::Vector3d n = (c[3] - c[0]).cross(c[1] - c[0]).normalized();
  const Eigen::Vector2f tl{0, 0}, tr{1, 0}, br{1, 1}, bl{0, 1};
  // Counter-clockwise as seen from the front: top-left, bottom-left, bottom-right, top-right.
  triangle(c[0], c[3], c[2], n, color, layer, tl, bl, br);
  triangle(c[0], c[2], c[1], n, color, layer, tl, br, tr);
}

void MeshBuilder::box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, double yaw,
                      const Eigen::Vector3f& color) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  auto at = [&](double lx, double ly, double lz) {
    const double x = lx * half.x(), y = ly * half.y();
    return Eigen::Vector3d(center.x() + cs * x - sn * y, center.y() + sn * x + cs * y,
                           center.z() + lz * half.z());
  };
  // Each face: four corners seen from outside, top-left first, counter-clockwise order for quad().
  const std::array<std::array<Eigen::Vector3d, 4>, 6> faces = {{
      {at(1, -1, 1), at(1, 1, 1), at(1, 1, -1), at(1, -1, -1)},      // +x
      {at(-1, 1, 1), at(-1, -1, 1), at(-1, -1, -1), at(-1, 1, -1)},  // -x
      {at(1, 1, 1), at(-1, 1, 1), at(-1, 1, -1), at(1, 1, -1)},      // +y
      {at(-1, -1, 1), at(1, -1, 1), at(1, -1, -1), at(-1, -1, -1)},  // -y
      {at(-1, 1, 1), at(1, 1, 1), at(1, -1, 1), at(-1, -1, 1)},      // +z
      {at(-1, -1, -1), at(1, -1, -1), at(1, 1, -1), at(-1, 1, -1)},  // -z
  }};
  for (const auto& f : faces) quad(f, color, kPlain);
}

void MeshBuilder::cylinder(double x, double y, double z0, double z1, double radius, int segments,
                           const Eigen::Vector3f& color) {
  const Eigen::Vector3d up(0, 0, 1);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const Eigen::Vector3d d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d c0(x, y, z0), c1(x, y, z1);
    const Eigen::Vector3d b0 = c0 + radius * d0, b1 = c0 + radius * d1;
    const Eigen::Vector3d t0 = c1 + radius * d0, t1 = c1 + radius * d1;
    const Eigen::Vector3d n = (d0 + d1).normalized();
    triangle(b0, b1, t1, n, color, kPlain);
    triangle(b0, t1, t0, n, color, kPlain);
    triangle(c1, t0, t1, up, color, kPlain);
    triangle(c0, b1, b0, -up, color, kPlain);
  }
}

}  // namespace sar::render
