#include "app/gui/detections_panel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <imgui.h>

#include "app/gui/palette.h"

namespace sar::gui {

void draw_detections_panel(const Rect& r, const Snapshot& s, const UiContext& ui) {
  if (begin_panel("Last step", r)) {
    const world::World& w = ui.scene.world;
    if (s.last)
      ImGui::Text("action %s  reward %+.3f", sim::action_name(s.last->choice.action),
                  s.last->reward.total());
    else
      ImGui::TextDisabled("no step yet this episode");
    ImGui::Text("bumpers");
    for (auto [on, name] :
         {std::pair{s.observation.bumps.left, "L"}, std::pair{s.observation.bumps.front, "F"},
          std::pair{s.observation.bumps.right, "R"}}) {
      ImGui::SameLine();
      if (on)
        ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "[%s]", name);
      else
        ImGui::TextDisabled(" %s ", name);
    }
    ImGui::Text("pairs found %d / %d", static_cast<int>(s.discovered.size()), s.valid_pairs);
    if (!s.discovered.empty()) {
      std::string list = " ";
      for (int p : s.discovered) list += " " + std::to_string(p);
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(0.31f, 0.86f, 0.39f, 1.0f), "%s", list.c_str());
    }
    if (s.classifier) {
      const experiment::ClassifierCounts& c = s.classifier_counts;
      auto shown = [](const std::optional<double>& v) { return v ? *v : std::nan(""); };
      ImGui::Text("victim output, %d pairs judged:", c.sightings());
      ImGui::Text("  precision %.2f  recall %.2f", shown(c.precision()), shown(c.recall()));
      ImGui::Text("  %d victim%s confirmed", s.victims_confirmed,
                  s.victims_confirmed == 1 ? "" : "s");
    }
    ImGui::Separator();
    if (s.observation.tags.empty()) ImGui::TextDisabled("no tags seen this step");
    if (!s.observation.tags.empty() &&
        ImGui::BeginTable("tags", 4, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableSetupColumn("tag");
      ImGui::TableSetupColumn("role");
      ImGui::TableSetupColumn("pair");
      ImGui::TableSetupColumn("dist");
      ImGui::TableHeadersRow();
      for (const sensors::TagDetection& d : s.observation.tags) {
        const bool valid = d.pair >= 0 && w.pairs[static_cast<std::size_t>(d.pair)].valid;
        const ImVec4 col = ImGui::ColorConvertU32ToFloat4(palette::tag_color(d.pair, valid));
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(col, "%d", d.id);
        ImGui::TableNextColumn();
        ImGui::TextColored(col, "%s", d.pair >= 0 ? world::role_name(d.role) : "-");
        ImGui::TableNextColumn();
        if (d.pair >= 0)
          ImGui::TextColored(col, "%d %s", d.pair, valid ? "valid" : "invalid");
        else
          ImGui::TextDisabled("-");
        ImGui::TableNextColumn();
        ImGui::Text("%.1f m", d.distance);
      }
      ImGui::EndTable();
    }
    for (int p : s.observation.pairs) {
      const bool valid = w.pairs[static_cast<std::size_t>(p)].valid;
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(palette::tag_color(p, valid)),
                         "pair %d in view: %s", p, valid ? "valid (a victim)" : "not valid");
      // The victim output judged the nearest pair in view only (experiment/victim_tally.h).
      if (s.classifier && s.last && s.last->sighting_output && s.last->judged_pair == p) {
        const bool said = *s.last->sighting_output > experiment::kVictimThreshold;
        ImGui::TextColored(
            said == valid ? ImVec4(0.31f, 0.86f, 0.39f, 1.0f) : ImVec4(1.0f, 0.35f, 0.3f, 1.0f),
            "  victim output %.2f: %s (%s)", *s.last->sighting_output,
            said ? "victim" : "no victim", said == valid ? "right" : "wrong");
      }
    }
  }
  ImGui::End();
}

}  // namespace sar::gui
