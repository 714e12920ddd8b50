#pragma once
/// ExplorationPanel: the 5 x 5 exploration grid around the robot as a heat map of each cell's
/// unexplored fraction, the exploring (inner 8) and sensing (outer 16) rings marked, and the two
/// deltas the reward and state use.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"

namespace sar::gui {

/// Draws the grid of the last step.
void draw_exploration_panel(const Rect& r, const Snapshot& s, const UiContext& ui);

}  // namespace sar::gui
