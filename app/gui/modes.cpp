#include "app/gui/modes.h"

namespace sar::gui {

const std::array<ModeInfo, 7>& modes() {
  // A mode that is not built shows greyed out with its reason (available false).
  static const std::array<ModeInfo, 7> list{{
      {Mode::Train, "train", "train (Q-learning)", true, ""},
      {Mode::Evaluate, "evaluate", "evaluate (tau_min)", true, ""},
      {Mode::RandomWalk, "random", "random walk (tau 1)", true, ""},
      {Mode::Frontier, "frontier", "frontier (Yamauchi)", true, ""},
      {Mode::Tabular, "tabular", "tabular Q (collisions)", true, ""},
      {Mode::Search, "search", "searcher (learned goals)", true, ""},
      {Mode::Teleop, "teleop", "teleop (arrows / WASD)", true, ""},
  }};
  return list;
}

const ModeInfo& mode_info(Mode mode) {
  for (const ModeInfo& m : modes())
    if (m.mode == mode) return m;
  return modes()[0];
}

std::optional<Mode> parse_mode(const std::string& id) {
  for (const ModeInfo& m : modes())
    if (id == m.id) return m.mode;
  return std::nullopt;
}

std::string mode_ids() {
  std::string s;
  for (const ModeInfo& m : modes()) {
    if (!s.empty()) s += '|';
    s += m.id;
  }
  return s;
}

}  // namespace sar::gui
