#pragma once
/// OverlayRenderer: coloured lines, triangles and textured floor quads drawn over a SceneRenderer
/// frame (scan rays, the robot's trail, detected-tag highlights, the cost-map on the floor).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/gl.h"
#include "render/shader_program.h"
#include "render/view_camera.h"

namespace sar::render {

/// One overlay vertex: world position, straight (not premultiplied) RGBA, texture coordinate.
struct OverlayVertex {
  float position[3];
  float color[4];
  float uv[2];
};

/// Streams overlay geometry to the GPU each call; alpha-blended, depth-tested, no depth writes.
class OverlayRenderer {
 public:
  /// Builds the program and buffers; needs a current GL 3.3 context.
  OverlayRenderer();
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  /// GL_LINES: every two vertices make a segment.
  void lines(const ViewCamera& camera, const std::vector<OverlayVertex>& vertices) const;
  /// GL_TRIANGLES: every three vertices make a triangle.
  void triangles(const ViewCamera& camera, const std::vector<OverlayVertex>& vertices) const;
  /// The texture stretched over the floor rectangle box at height z (texture row 0 at box's north
  /// edge, as images are stored top row first).
  void floor_image(const ViewCamera& camera, GLuint texture, const Eigen::AlignedBox2d& box,
                   float z) const;

  /// A vertex from a position and colour.
  static OverlayVertex vertex(const Eigen::Vector3d& p, const Eigen::Vector4f& rgba);

 private:
  void draw(const ViewCamera& camera, GLenum mode, const std::vector<OverlayVertex>& v,
            GLuint texture) const;

  ShaderProgram program_;
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
};

}  // namespace sar::render
