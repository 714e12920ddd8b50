#include "app/gui/layout.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace sar::gui {

Layout layout_for(float width, float height) {
  // Column and row boundaries at 1280 x 800, scaled with the display; whole pixels so that
  // neighbouring panels share their edges exactly.
  const float sx = width / 1280.0f, sy = height / 800.0f;
  auto X = [&](float v) { return std::round(v * sx); };
  auto Y = [&](float v) { return std::round(v * sy); };
  const float status_h = std::max(22.0f, Y(22.0f));
  const float bottom = height - status_h;
  const float left = X(258), mid = X(758), right_mid = X(1019);
  const float ctl_bottom = Y(468), view_bottom = Y(396);
  const float kin_bottom = Y(232),
              row2_bottom = std::round(kin_bottom + (bottom - kin_bottom) / 2.0f);
  Layout l;
  l.controls = {0, 0, left, ctl_bottom};
  l.qvalues = {0, ctl_bottom, left, bottom - ctl_bottom};
  l.view3d = {left, 0, mid - left, view_bottom};
  l.plots = {left, view_bottom, mid - left, bottom - view_bottom};
  l.kinect = {mid, 0, width - mid, kin_bottom};
  l.costmap = {mid, kin_bottom, right_mid - mid, row2_bottom - kin_bottom};
  l.scan = {right_mid, kin_bottom, width - right_mid, row2_bottom - kin_bottom};
  l.exploration = {mid, row2_bottom, right_mid - mid, bottom - row2_bottom};
  l.detections = {right_mid, row2_bottom, width - right_mid, bottom - row2_bottom};
  l.status = {0, bottom, width, status_h};
  return l;
}

bool begin_panel(const char* title, const Rect& r, int extra_flags) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  // The panels tile the display, and the UI target is cleared to the window background's colour
  // (ui_target.cpp): a background per panel would only fill every pixel a second time, blended,
  // which llvmpipe pays for at 1280 x 800 in every frame.
  const int flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                    ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground |
                    extra_flags;
  const bool open = ImGui::Begin(title, nullptr, flags);
  // ImGui draws no border around a window without background: draw it as ImGui would have
  // (AddRect of the window's rect in the border colour), over the whole window, not its content.
  const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  const ImVec2 q(p.x + size.x, p.y + size.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(p, q, false);
  dl->AddRect(p, q, ImGui::GetColorU32(ImGuiCol_Border), 0.0f, 0,
              ImGui::GetStyle().WindowBorderSize);
  dl->PopClipRect();
  return open;
}

}  // namespace sar::gui
