#include "app/gui/status_bar.h"

#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace sar::gui {

void draw_status_bar(const Rect& r, const Snapshot& s, const UiContext& ui, double ui_fps) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 3));
  if (begin_panel("##status", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
    const long t = std::lround(s.sim_time);
    char rates[96];
    if (ui.headless)
      std::snprintf(rates, sizeof rates, "steps/s -  real time x -");
    else
      std::snprintf(rates, sizeof rates, "%.0f steps/s  %.0fx real time  UI %.0f fps",
                    s.steps_per_second, s.realtime_factor, ui_fps);
    ImGui::Text(
        "%s  |  step %ld  |  episode %d (step %ld)  |  sim time %ld:%02ld:%02ld  |  %s  |  %s, %s "
        "sensors, seed %llu",
        s.running ? "RUNNING" : "PAUSED", s.step, s.episode, s.episode_step, t / 3600,
        (t / 60) % 60, t % 60, rates, mode_info(s.mode).id, s.sensors.c_str(),
        static_cast<unsigned long long>(s.seed));
    if (!ui.headless && ImGui::IsItemHovered()) {
      // Where the UI's frames go, the mean over the last second (app/gui/frame_profile.h).
      ImGui::BeginTooltip();
      ImGui::TextUnformatted(ui.profile.sync() ? "frame time, ms (GL finished per stage)"
                                               : "frame time, ms (UI thread)");
      double sum = 0.0;
      for (std::size_t i = 0; i < kFrameStages; ++i) {
        const double ms = ui.profile.mean_ms()[i];
        ImGui::Text("%-9s %6.2f", frame_stage_name(static_cast<FrameStage>(i)), ms);
        sum += ms;
      }
      ImGui::Text("%-9s %6.2f", "sum", sum);
      ImGui::EndTooltip();
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace sar::gui
