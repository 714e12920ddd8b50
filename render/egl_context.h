#pragma once
/// EglContext: a headless OpenGL 3.3 core context (Mesa surfaceless, or an EGL GPU device).

#include <memory>
#include <string>

namespace sar::render {

/// Owns an EGL display and context with no surface; drawing goes to framebuffer objects.
/// SAR_EGL_PLATFORM=surfaceless|device forces a platform; by default a GPU device is used when
/// the driver offers one (NVIDIA, or Mesa on a DRM device) and Mesa's surfaceless platform
/// otherwise.
class EglContext {
 public:
  /// Creates the context and makes it current on the calling thread; throws RuntimeFailure.
  static std::unique_ptr<EglContext> create_headless();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread.
  void make_current();
  /// Releases the context from the calling thread.
  void release();
  /// "surfaceless" or "device"
  const std::string& platform() const { return platform_; }
  /// GL_RENDERER and GL_VERSION of the context, for logs.
  std::string describe() const;

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
};

}  // namespace sar::render
