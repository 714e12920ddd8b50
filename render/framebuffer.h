#pragma once
/// Framebuffer: an offscreen render target with colour (RGBA8) and linear depth (R32F, metres).

#include <cstdint>
#include <vector>

#include "engine/sensors/rgbd_source.h"
#include "render/gl.h"

namespace sar::render {

/// FBO with two colour attachments and a depth buffer. Read-backs return rows top-down.
class Framebuffer {
 public:
  /// Allocates a width x height target; throws RuntimeFailure when GL rejects it.
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  /// Binds for drawing, sets the viewport and clears colour to `clear_rgb` and depth to none.
  void begin(float clear_r, float clear_g, float clear_b);
  /// Binds for drawing and sets the viewport, clearing nothing (for draws scissored to parts of
  /// the target, each cleared with clear() under its scissor).
  void bind();
  /// Clears colour, linear depth and the depth buffer as begin() does, within the scissor box
  /// when the scissor test is on.
  void clear(float clear_r, float clear_g, float clear_b);
  /// Reads the colour attachment as RGB8, top row first (glReadPixels is bottom-up).
  void read_rgb(std::vector<std::uint8_t>& out);
  /// Reads the colour attachment as RGBA8, top row first.
  void read_rgba(std::vector<std::uint8_t>& out);
  /// Reads the colour attachment as RGBA8 in GL's row order, bottom row first (no flip: the
  /// cheapest read-back, for callers that convert the pixels anyway).
  void read_rgba_bottom_up(std::vector<std::uint8_t>& out);
  /// Reads the colour of image rect r (top-down coordinates, within the target) as RGBA8 in GL's
  /// row order: out holds r.height() rows of r.width() pixels, the rect's bottom row first.
  void read_rgba_rect_bottom_up(const sensors::PixelRect& r, std::vector<std::uint8_t>& out);
  /// Reads the linear depth attachment (metres along the view axis, 0 = nothing hit), top row
  /// first.
  void read_depth(std::vector<float>& out);
  /// Reads only image rows [first_row, first_row + rows) (top-down) of the linear depth into
  /// their place in out, which is sized width * height; the other rows are left as they were.
  void read_depth_rows(std::vector<float>& out, int first_row, int rows);

  int width() const { return width_; }
  int height() const { return height_; }
  /// The colour texture, for display in the GUI.
  GLuint color_texture() const { return color_; }

 private:
  template <typename T>
  void read(GLenum attachment, GLenum format, GLenum type, int channels, std::vector<T>& out);

  int width_;
  int height_;
  GLuint fbo_ = 0;
  GLuint color_ = 0;
  GLuint depth_linear_ = 0;
  GLuint depth_rb_ = 0;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace sar::render
