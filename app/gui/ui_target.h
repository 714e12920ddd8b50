#pragma once
/// UiTarget: the RGBA8 framebuffer the UI is drawn into for a screenshot, in the window and
/// headless alike, so a screenshot is the same pixels either way (docs/architecture.md §14). The
/// window draws its frames straight into its own back buffer (render_to_window) and draws the
/// same draw data into the target only for a screenshot: a blit of every frame cost ~2 ms.

#include <memory>

#include "image/image.h"
#include "render/color_target.h"

namespace sar::gui {

/// Renders ImGui's draw data into an offscreen target of the display's size.
class UiTarget {
 public:
  /// Draws the last ImGui::Render() output into a width x height target (re-sized on demand).
  void render(int width, int height);
  /// Draws the last ImGui::Render() output into the current window's default framebuffer.
  static void render_to_window(int width, int height);
  /// The target's pixels as RGB, top row first.
  image::Image read_rgb() const;

 private:
  std::unique_ptr<render::ColorTarget> target_;
};

}  // namespace sar::gui
