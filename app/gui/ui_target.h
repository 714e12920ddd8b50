#pragma once
/// UiTarget: the RGBA8 framebuffer the whole UI is drawn into, in the window and headless alike,
/// so a screenshot is the same pixels either way (docs/architecture.md §14).

#include <memory>

#include "image/image.h"
#include "render/color_target.h"

namespace sar::gui {

/// Renders ImGui's draw data into an offscreen target of the display's size.
class UiTarget {
 public:
  /// Draws the last ImGui::Render() output into a width x height target (re-sized on demand).
  void render(int width, int height);
  /// Shows the target in the current window's default framebuffer.
  void present(int window_width, int window_height) const;
  /// The target's pixels as RGB, top row first.
  image::Image read_rgb() const;

 private:
  std::unique_ptr<render::ColorTarget> target_;
};

}  // namespace sar::gui
