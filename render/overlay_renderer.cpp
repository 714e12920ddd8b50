#include "render/overlay_renderer.h"

#include <cstddef>

namespace sar::render {

OverlayRenderer::OverlayRenderer() : program_("overlay.vert", "overlay.frag") {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  float_attrib(0, 3, sizeof(OverlayVertex), offsetof(OverlayVertex, position));
  float_attrib(1, 4, sizeof(OverlayVertex), offsetof(OverlayVertex, color));
  float_attrib(2, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, uv));
  glBindVertexArray(0);
}

OverlayRenderer::~OverlayRenderer() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

OverlayVertex OverlayRenderer::vertex(const Eigen::Vector3d& p, const Eigen::Vector4f& c) {
  return OverlayVertex{
      {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
      {c[0], c[1], c[2], c[3]},
      {0.0f, 0.0f}};
}

void OverlayRenderer::draw(const ViewCamera& camera, GLenum mode,
                           const std::vector<OverlayVertex>& v, GLuint texture) const {
  if (v.empty()) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  // Colour blends; destination alpha stays (the target is shown as an opaque image).
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  program_.use();
  program_.set("u_view", camera.view);
  program_.set("u_projection", camera.projection);
  program_.set("u_textured", texture != 0 ? 1 : 0);
  program_.set("u_texture", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(OverlayVertex)), v.data(),
               GL_STREAM_DRAW);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void OverlayRenderer::lines(const ViewCamera& camera, const std::vector<OverlayVertex>& v) const {
  draw(camera, GL_LINES, v, 0);
}

void OverlayRenderer::triangles(const ViewCamera& camera,
                                const std::vector<OverlayVertex>& v) const {
  draw(camera, GL_TRIANGLES, v, 0);
}

void OverlayRenderer::floor_image(const ViewCamera& camera, GLuint texture,
                                  const Eigen::AlignedBox2d& box, float z) const {
  const float x0 = static_cast<float>(box.min().x()), x1 = static_cast<float>(box.max().x());
  const float y0 = static_cast<float>(box.min().y()), y1 = static_cast<float>(box.max().y());
  auto v = [z](float x, float y, float u, float t) {
    return OverlayVertex{{x, y, z}, {1.0f, 1.0f, 1.0f, 1.0f}, {u, t}};
  };
  // v = 0 is the image's top row, the box's north edge.
  const std::vector<OverlayVertex> quad = {v(x0, y1, 0, 0), v(x0, y0, 0, 1), v(x1, y0, 1, 1),
                                           v(x0, y1, 0, 0), v(x1, y0, 1, 1), v(x1, y1, 1, 0)};
  draw(camera, GL_TRIANGLES, quad, texture);
}

}  // namespace sar::render
