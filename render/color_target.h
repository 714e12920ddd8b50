#pragma once
/// ColorTarget: an offscreen RGBA8 render target with no depth, for 2D drawing (the GUI's panels).

#include <cstdint>
#include <vector>

#include "render/gl.h"

namespace sar::render {

/// A colour-only framebuffer object. Read-backs return rows top-down.
class ColorTarget {
 public:
  /// Allocates a width x height target; throws RuntimeFailure when GL rejects it.
  ColorTarget(int width, int height);
  ~ColorTarget();
  ColorTarget(const ColorTarget&) = delete;
  ColorTarget& operator=(const ColorTarget&) = delete;

  /// Binds for drawing, sets the viewport and clears to the colour (alpha 1).
  void begin(float r, float g, float b);
  /// Reads the target as RGB8, top row first.
  void read_rgb(std::vector<std::uint8_t>& out) const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  GLuint fbo_ = 0;
  GLuint color_ = 0;
};

}  // namespace sar::render
