#include "app/gui/ui_target.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace sar::gui {

void UiTarget::render(int width, int height) {
  if (!target_ || target_->width() != width || target_->height() != height)
    target_ = std::make_unique<render::ColorTarget>(width, height);
  target_->begin(0.09f, 0.09f, 0.11f);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void UiTarget::present(int window_width, int window_height) const {
  if (target_) target_->blit_to_default(window_width, window_height);
}

image::Image UiTarget::read_rgb() const {
  image::Image img{target_->width(), target_->height(), 3, {}};
  target_->read_rgb(img.pixels);
  return img;
}

}  // namespace sar::gui
