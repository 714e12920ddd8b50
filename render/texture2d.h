#pragma once
/// Texture2D: an RGBA8 GL texture that images (costmap, Kinect frames) are uploaded into for
/// display.

#include <cstdint>

#include "render/gl.h"

namespace sar::render {

/// A 2D texture re-sized on demand; needs a current GL context for its whole life.
class Texture2D {
 public:
  /// nearest: sample without interpolation (cell maps); otherwise linear.
  explicit Texture2D(bool nearest = false);
  ~Texture2D();
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;

  /// Uploads width x height pixels of 1, 3 or 4 bytes each, top row first (row 0 = v 0).
  void upload(int width, int height, int channels, const std::uint8_t* pixels);
  /// Uploads rows [first_row, first_row + rows) of a width x height image (`pixels` is all of
  /// it, top row first): the whole image when the texture has another size.
  void upload_rows(int width, int height, int channels, const std::uint8_t* pixels, int first_row,
                   int rows);

  GLuint id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GLuint id_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace sar::render
