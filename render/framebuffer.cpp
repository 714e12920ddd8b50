#include "render/framebuffer.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "engine/core/error.h"

namespace sar::render {
namespace {

GLuint make_texture(GLint internal, GLenum format, GLenum type, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
  // Nearest: the GUI shows a target 1:1 (the 3D view), where it gives the same pixels as linear,
  // and llvmpipe samples it for less.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw LogicError("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range (1..16384)");
  color_ = make_texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, width, height);
  depth_linear_ = make_texture(GL_R32F, GL_RED, GL_FLOAT, width, height);
  glGenRenderbuffers(1, &depth_rb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, depth_linear_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  const GLenum bufs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, bufs);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeFailure("OpenGL framebuffer incomplete (status 0x" + std::to_string(status) + ")");
}

Framebuffer::~Framebuffer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &depth_rb_);
  glDeleteTextures(1, &color_);
  glDeleteTextures(1, &depth_linear_);
}

void Framebuffer::begin(float clear_r, float clear_g, float clear_b) {
  bind();
  glDisable(GL_SCISSOR_TEST);  // the whole target
  clear(clear_r, clear_g, clear_b);
}

void Framebuffer::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::clear(float clear_r, float clear_g, float clear_b) {
  const float color[4] = {clear_r, clear_g, clear_b, 1.0f};
  const float no_depth[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, color);
  glClearBufferfv(GL_COLOR, 1, no_depth);
  glClear(GL_DEPTH_BUFFER_BIT);
}

template <typename T>
void Framebuffer::read(GLenum attachment, GLenum format, GLenum type, int channels,
                       std::vector<T>& out) {
  const std::size_t row = static_cast<std::size_t>(width_) * channels * sizeof(T);
  scratch_.resize(row * height_);
  out.resize(static_cast<std::size_t>(width_) * height_ * channels);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, format, type, scratch_.data());
  // glReadPixels delivers the bottom row first; images are stored top row first.
  auto* dst = reinterpret_cast<std::uint8_t*>(out.data());
  for (int y = 0; y < height_; ++y)
    std::memcpy(dst + row * y, scratch_.data() + row * (height_ - 1 - y), row);
}

void Framebuffer::read_depth_rows(std::vector<float>& out, int first_row, int rows) {
  first_row = std::clamp(first_row, 0, height_);
  rows = std::clamp(rows, 0, height_ - first_row);
  out.resize(static_cast<std::size_t>(width_) * height_);
  if (rows == 0) return;
  const std::size_t row = static_cast<std::size_t>(width_) * sizeof(float);
  scratch_.resize(row * rows);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Image row v is GL row height - 1 - v: the band starts at GL row height - first_row - rows.
  glReadPixels(0, height_ - first_row - rows, width_, rows, GL_RED, GL_FLOAT, scratch_.data());
  auto* dst = reinterpret_cast<std::uint8_t*>(out.data());
  for (int y = 0; y < rows; ++y)
    std::memcpy(dst + row * static_cast<std::size_t>(first_row + y),
                scratch_.data() + row * (rows - 1 - y), row);
}

void Framebuffer::read_rgb(std::vector<std::uint8_t>& out) {
  read(GL_COLOR_ATTACHMENT0, GL_RGB, GL_UNSIGNED_BYTE, 3, out);
}
void Framebuffer::read_rgba(std::vector<std::uint8_t>& out) {
  read(GL_COLOR_ATTACHMENT0, GL_RGBA, GL_UNSIGNED_BYTE, 4, out);
}
void Framebuffer::read_rgba_bottom_up(std::vector<std::uint8_t>& out) {
  out.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
}

void Framebuffer::read_rgba_rect_bottom_up(const sensors::PixelRect& r,
                                           std::vector<std::uint8_t>& out) {
  out.resize(static_cast<std::size_t>(std::max(0L, r.area())) * 4);
  if (r.width() <= 0 || r.height() <= 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Image row v is GL row height - 1 - v: the rect's bottom row y1 - 1 is GL row height - y1.
  glReadPixels(r.x0, height_ - r.y1, r.width(), r.height(), GL_RGBA, GL_UNSIGNED_BYTE, out.data());
}

void Framebuffer::read_depth(std::vector<float>& out) {
  read(GL_COLOR_ATTACHMENT1, GL_RED, GL_FLOAT, 1, out);
}

}  // namespace sar::render
