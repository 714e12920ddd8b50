#pragma once
/// StatusBar: step, episode, simulated time, steps/s and speed against real time, UI frame rate.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"

namespace sar::gui {

/// Draws the bottom strip. ui_fps < 0 hides the frame rate; headless hides every wall-clock number.
void draw_status_bar(const Rect& r, const Snapshot& s, const UiContext& ui, double ui_fps);

}  // namespace sar::gui
