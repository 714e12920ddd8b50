#include "app/gui/ui_target.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace sar::gui {

namespace {

/// The panels draw no background of their own (layout.cpp begin_panel): the clear is it.
void clear_to_window_background() {
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glDisable(GL_SCISSOR_TEST);
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

void UiTarget::render(int width, int height) {
  if (!target_ || target_->width() != width || target_->height() != height)
    target_ = std::make_unique<render::ColorTarget>(width, height);
  target_->begin(0.0f, 0.0f, 0.0f);
  clear_to_window_background();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void UiTarget::render_to_window(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  clear_to_window_background();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

image::Image UiTarget::read_rgb() const {
  image::Image img{target_->width(), target_->height(), 3, {}};
  target_->read_rgb(img.pixels);
  return img;
}

}  // namespace sar::gui
