#include "render/texture2d.h"

namespace sar::render {
namespace {

/// The GL pixel format of 1, 3 or 4 channels of bytes.
GLenum format_of(int channels) { return channels == 4 ? GL_RGBA : channels == 3 ? GL_RGB : GL_RED; }

}  // namespace

Texture2D::Texture2D(bool nearest) {
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  const GLint filter = nearest ? GL_NEAREST : GL_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Texture2D::~Texture2D() { glDeleteTextures(1, &id_); }

void Texture2D::upload(int width, int height, int channels, const std::uint8_t* pixels) {
  const GLenum format = format_of(channels);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (width != width_ || height != height_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, format, GL_UNSIGNED_BYTE, pixels);
    width_ = width;
    height_ = height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, format, GL_UNSIGNED_BYTE, pixels);
  }
  // A grey image shows grey, not red: replicate the one channel.
  const GLint swizzle[4] = {GL_RED, channels == 1 ? GL_RED : GL_GREEN,
                            channels == 1 ? GL_RED : GL_BLUE, channels == 4 ? GL_ALPHA : GL_ONE};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
}

void Texture2D::upload_rows(int width, int height, int channels, const std::uint8_t* pixels,
                            int first_row, int rows) {
  if (width != width_ || height != height_) return upload(width, height, channels, pixels);
  if (rows <= 0) return;
  const GLenum format = format_of(channels);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, first_row, width_, rows, format, GL_UNSIGNED_BYTE,
                  pixels + static_cast<std::size_t>(first_row) * width_ * channels);
}

}  // namespace sar::render
