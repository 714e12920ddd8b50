#include "app/gui/controls_panel.h"

#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

namespace sar::gui {
namespace {

struct Speed {
  int steps_per_frame;
  const char* label;
};
constexpr Speed kSpeeds[] = {{1, "1 step / frame"},    {2, "2 steps / frame"},
                             {5, "5 steps / frame"},   {10, "10 steps / frame"},
                             {50, "50 steps / frame"}, {0, "as fast as possible"}};

ImVec2 centre_of_last_item() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
}

}  // namespace

ControlsPanel::ControlsPanel(std::uint64_t seed, std::string checkpoint)
    : seed_(static_cast<int>(seed)), checkpoint_(std::move(checkpoint)) {}

void ControlsPanel::draw(const Rect& r, const Snapshot& s, UiContext& ui) {
  if (begin_panel("Controls", r)) {
    ImGui::PushItemWidth(-1.0f);
    draw_run(s, ui);
    ImGui::Separator();
    draw_learning(s, ui);
    ImGui::Separator();
    draw_files(s, ui);
    ImGui::PopItemWidth();
  }
  ImGui::End();
}

void ControlsPanel::draw_run(const Snapshot& s, UiContext& ui) {
  for (const ModeInfo& m : modes()) {
    if (!m.available) ImGui::BeginDisabled();
    // An unbuilt mode stays in the list, greyed out, saying why.
    const char* label = m.available ? m.label : m.unavailable;
    if (ImGui::RadioButton(label, s.mode == m.mode) && s.mode != m.mode)
      ui.send(cmd::SetMode{m.mode});
    if (m.mode == Mode::Teleop) ui.teleop_button = centre_of_last_item();
    if (!m.available) ImGui::EndDisabled();
  }
  const float w = (ImGui::GetContentRegionAvail().x - 3 * ImGui::GetStyle().ItemSpacing.x) / 4.0f;
  if (ImGui::Button(s.running ? "Running" : "Play", ImVec2(w, 0))) ui.send(cmd::Play{});
  ui.play_button = centre_of_last_item();
  ImGui::SameLine();
  if (ImGui::Button("Pause", ImVec2(w, 0))) ui.send(cmd::Pause{});
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(w, 0))) ui.send(cmd::Step{});
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(w, 0))) ui.send(cmd::ResetEpisode{});

  for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i)
    if (kSpeeds[i].steps_per_frame == s.steps_per_frame) speed_index_ = i;
  if (ImGui::BeginCombo("##speed", kSpeeds[speed_index_].label)) {
    for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i)
      if (ImGui::Selectable(kSpeeds[i].label, i == speed_index_)) {
        speed_index_ = i;
        ui.send(cmd::SetSpeed{kSpeeds[i].steps_per_frame});
      }
    ImGui::EndCombo();
  }

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Sensors");
  ImGui::SameLine();
  if (ImGui::RadioButton("rendered", s.sensors == "rendered") && s.sensors != "rendered")
    ui.send(cmd::SetSensors{"rendered"});
  ImGui::SameLine();
  if (ImGui::RadioButton("geometric", s.sensors == "geometric") && s.sensors != "geometric")
    ui.send(cmd::SetSensors{"geometric"});

  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Seed");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.5f);
  ImGui::InputInt("##seed", &seed_);
  if (seed_ < 0) seed_ = 0;
  ImGui::SameLine();
  if (ImGui::Button("Restart", ImVec2(-1.0f, 0)))
    ui.send(cmd::Restart{static_cast<std::uint64_t>(seed_)});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("New network from this seed, new episode, step 0");
}

void ControlsPanel::draw_learning(const Snapshot& s, UiContext& ui) {
  if (schedule_steps_ == 0) schedule_steps_ = static_cast<int>(s.schedule_steps);
  if (ImGui::Checkbox("override tau", &tau_on_))
    ui.send(cmd::SetTau{tau_on_ ? std::optional<double>(tau_) : std::nullopt});
  ImGui::SameLine();
  if (std::isnan(s.tau_next))
    ImGui::TextDisabled("(none in this mode)");
  else
    ImGui::Text("next %.4f", s.tau_next);
  if (tau_on_) {
    if (ImGui::SliderFloat("##tau", &tau_, 0.005f, 1.0f, "tau %.3f", ImGuiSliderFlags_Logarithmic))
      ui.send(cmd::SetTau{static_cast<double>(tau_)});
  } else {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("decays over");
    ImGui::SameLine();
    if (ImGui::InputInt("##decay", &schedule_steps_, 100, 1000,
                        ImGuiInputTextFlags_EnterReturnsTrue))
      ui.send(cmd::SetScheduleSteps{std::max(1, schedule_steps_)});
  }
  auto rates = [&] {
    ui.send(cmd::SetLearningRates{alpha_nn_on_ ? std::optional<double>(alpha_nn_) : std::nullopt,
                                  alpha_rl_on_ ? std::optional<double>(alpha_rl_) : std::nullopt});
  };
  // The labels show the rates in effect; ticking one overrides it with its slider.
  char label[48];
  std::snprintf(label, sizeof label, "a_NN %.3f###ann_on", s.alpha_nn);
  if (ImGui::Checkbox(label, &alpha_nn_on_)) rates();
  ImGui::SameLine();
  std::snprintf(label, sizeof label, "a_RL %.3f###arl_on", s.alpha_rl);
  if (ImGui::Checkbox(label, &alpha_rl_on_)) rates();
  if (alpha_nn_on_ && ImGui::SliderFloat("##ann", &alpha_nn_, 0.001f, 1.0f, "alpha_NN %.3f",
                                         ImGuiSliderFlags_Logarithmic))
    rates();
  if (alpha_rl_on_ && ImGui::SliderFloat("##arl", &alpha_rl_, 0.001f, 1.0f, "alpha_RL %.3f",
                                         ImGuiSliderFlags_Logarithmic))
    rates();
}

void ControlsPanel::draw_files(const Snapshot& s, UiContext& ui) {
  ImGui::InputText("##ckpt", &checkpoint_);
  const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button("Save ckpt", ImVec2(w, 0))) ui.send(cmd::Save{checkpoint_});
  ImGui::SameLine();
  if (ImGui::Button("Load ckpt", ImVec2(w, 0))) ui.send(cmd::Load{checkpoint_});
  ImGui::SameLine();
  if (ImGui::Button("Screenshot", ImVec2(w, 0))) ui.screenshot_requested = true;
  if (!s.message.empty()) ImGui::TextWrapped("%s", s.message.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "Space play/pause  N step  R reset  P/F12 shot  Esc quit  teleop: arrows/WASD, "
      "Q/E 15 deg, S turn around");
  ImGui::PopStyleColor();
}

}  // namespace sar::gui
