#include "render/color_target.h"

#include <cstring>
#include <string>

#include "engine/core/error.h"

namespace sar::render {

ColorTarget::ColorTarget(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw LogicError("render target size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range (1..16384)");
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RuntimeFailure("OpenGL render target incomplete (status 0x" + std::to_string(status) +
                         ")");
}

ColorTarget::~ColorTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
}

void ColorTarget::begin(float r, float g, float b) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void ColorTarget::read_rgb(std::vector<std::uint8_t>& out) const {
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  std::vector<std::uint8_t> flipped(row * height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, flipped.data());
  out.resize(row * height_);
  for (int y = 0; y < height_; ++y)  // glReadPixels is bottom-up
    std::memcpy(out.data() + row * y, flipped.data() + row * (height_ - 1 - y), row);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace sar::render
