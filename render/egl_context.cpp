#include "render/egl_context.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "engine/core/error.h"
#include "render/gl.h"

namespace sar::render {
namespace {

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <typename F>
F egl_proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

/// A hardware EGL device (not Mesa's software one), or EGL_NO_DEVICE_EXT.
EGLDeviceEXT find_gpu_device(const char* client_extensions) {
  if (!has_extension(client_extensions, "EGL_EXT_device_enumeration") ||
      !has_extension(client_extensions, "EGL_EXT_platform_device"))
    return EGL_NO_DEVICE_EXT;
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (query_devices == nullptr || query_string == nullptr) return EGL_NO_DEVICE_EXT;
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return EGL_NO_DEVICE_EXT;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  query_devices(count, devices.data(), &count);
  for (EGLDeviceEXT d : devices) {
    const char* ext = query_string(d, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_MESA_device_software")) return d;
  }
  return EGL_NO_DEVICE_EXT;
}

std::string egl_error_text(const char* what) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " (EGL error 0x%04x)", static_cast<unsigned>(eglGetError()));
  return std::string(what) + buf;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create_headless() {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (get_platform_display == nullptr)
    throw RuntimeFailure("EGL: eglGetPlatformDisplayEXT is missing; is libegl-mesa0 installed?");

  const char* forced = std::getenv("SAR_EGL_PLATFORM");
  const std::string want = forced != nullptr ? forced : "";
  if (!want.empty() && want != "device" && want != "surfaceless")
    throw InputError("SAR_EGL_PLATFORM must be 'device' or 'surfaceless', not '" + want + "'");

  std::unique_ptr<EglContext> ctx(new EglContext());
  EGLDisplay dpy = EGL_NO_DISPLAY;
  if (want != "surfaceless") {
    if (EGLDeviceEXT dev = find_gpu_device(client_ext); dev != EGL_NO_DEVICE_EXT) {
      dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, dev, nullptr);
      ctx->platform_ = "device";
    } else if (want == "device") {
      throw RuntimeFailure("EGL: SAR_EGL_PLATFORM=device but no GPU EGL device was found");
    }
  }
  if (dpy == EGL_NO_DISPLAY) {
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless"))
      throw RuntimeFailure(
          "EGL: neither a GPU device nor Mesa's surfaceless platform is available");
    dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    ctx->platform_ = "surfaceless";
  }
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor))
    throw RuntimeFailure(egl_error_text("EGL: cannot initialise the display"));
  ctx->display_ = dpy;

  // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which a headless display has none of; ask for
  // pbuffer-capable configs, then for any surface type at all (0 matches every config).
  EGLConfig config = nullptr;
  EGLint n_configs = 0;
  for (EGLint surface_type : {EGLint{EGL_PBUFFER_BIT}, EGLint{0}}) {
    const EGLint config_attribs[] = {EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_SURFACE_TYPE,
                                     surface_type,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    if (eglChooseConfig(dpy, config_attribs, &config, 1, &n_configs) && n_configs > 0) break;
  }
  if (n_configs < 1) throw RuntimeFailure(egl_error_text("EGL: no OpenGL-capable config"));
  if (!eglBindAPI(EGL_OPENGL_API)) throw RuntimeFailure(egl_error_text("EGL: cannot bind OpenGL"));
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext c = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (c == EGL_NO_CONTEXT)
    throw RuntimeFailure(egl_error_text("EGL: cannot create an OpenGL 3.3 core context"));
  ctx->context_ = c;
  ctx->make_current();
  return ctx;
}

EglContext::~EglContext() {
  auto dpy = static_cast<EGLDisplay>(display_);
  if (dpy == EGL_NO_DISPLAY) return;
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != nullptr) eglDestroyContext(dpy, static_cast<EGLContext>(context_));
  // No eglTerminate: the display handle is shared by every context on the same platform, and
  // terminating it would pull the rug from under another EglContext alive in this process.
}

void EglContext::make_current() {
  if (!eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(context_)))
    throw RuntimeFailure(egl_error_text("EGL: cannot make the context current"));
}

void EglContext::release() {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

std::string EglContext::describe() const {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s != nullptr ? s : "?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION) + ", EGL " + platform_;
}

}  // namespace sar::render
