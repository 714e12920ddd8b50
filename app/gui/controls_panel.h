#pragma once
/// ControlsPanel: mode, play / pause / step, speed, seed, reset, tau and learning-rate overrides,
/// sensor backend, checkpoints, screenshot.

#include <string>

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"

namespace sar::gui {

/// The run's controls; edits are sent to the worker as commands.
class ControlsPanel {
 public:
  /// checkpoint: the path Save and Load start with.
  ControlsPanel(std::uint64_t seed, std::string checkpoint);
  void draw(const Rect& r, const Snapshot& s, UiContext& ui);

 private:
  void draw_run(const Snapshot& s, UiContext& ui);
  void draw_learning(const Snapshot& s, UiContext& ui);
  void draw_files(const Snapshot& s, UiContext& ui);

  int seed_;
  int speed_index_ = 0;
  bool tau_on_ = false;
  float tau_ = 0.1f;
  bool alpha_nn_on_ = false, alpha_rl_on_ = false;
  float alpha_nn_ = 0.3f, alpha_rl_ = 0.1f;
  int schedule_steps_ = 0;
  std::string checkpoint_;
};

}  // namespace sar::gui
