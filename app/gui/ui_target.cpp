#include "app/gui/ui_target.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace sar::gui {

namespace {

/// The panels draw no background of their own (layout.cpp begin_panel): the clear is it.
ImVec4 window_background() { return ImGui::GetStyle().Colors[ImGuiCol_WindowBg]; }

}  // namespace

void UiTarget::render(int width, int height) {
  if (!target_ || target_->width() != width || target_->height() != height)
    target_ = std::make_unique<render::ColorTarget>(width, height);
  const ImVec4 bg = window_background();
  target_->begin(bg.x, bg.y, bg.z);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void UiTarget::render_to_window(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  const ImVec4 bg = window_background();
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

image::Image UiTarget::read_rgb() const {
  image::Image img{target_->width(), target_->height(), 3, {}};
  target_->read_rgb(img.pixels);
  return img;
}

}  // namespace sar::gui
