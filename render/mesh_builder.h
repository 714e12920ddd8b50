#pragma once
/// MeshBuilder: appends boxes, cylinders and textured quads to a flat triangle list for the GPU.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace sar::render {

/// One vertex as the scene shaders read it.
struct Vertex {
  float position[3];
  float normal[3];
  float color[3];
  float uv[2];
  float layer;  ///< >= 0: tag texture layer; kPlain: flat colour; kFloor: floor checker
};

/// Builds triangle soups (no index buffer: the scenes are a few thousand vertices).
class MeshBuilder {
 public:
  static constexpr float kPlain = -1.0f;  ///< layer value of a flat-coloured surface
  static constexpr float kFloor = -2.0f;  ///< layer value of the checkered floor

  /// A box of half-extents `half` centred at `center`, rotated by yaw about z.
  void box(const Eigen::Vector3d& center, const Eigen::Vector3d& half, double yaw,
           const Eigen::Vector3f& color);
  /// An upright cylinder at (x, y) from z0 to z1, with caps.
  void cylinder(double x, double y, double z0, double z1, double radius, int segments,
                const Eigen::Vector3f& color);
  /// A planar quad with corners in order top-left, top-right, bottom-right, bottom-left
  /// (counter-clockwise seen from the front), uv (0,0) at top-left.
  void quad(const std::array<Eigen::Vector3d, 4>& corners, const Eigen::Vector3f& color,
            float layer);

  /// The triangles so far.
  const std::vector<Vertex>& vertices() const { return vertices_; }

 private:
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& n, const Eigen::Vector3f& color, float layer,
                const Eigen::Vector2f& ta = {0, 0}, const Eigen::Vector2f& tb = {0, 0},
                const Eigen::Vector2f& tc = {0, 0});
  std::vector<Vertex> vertices_;
};

}  // namespace sar::render
