#pragma once
/// PlotsPanel: total reward and its three terms, coverage and pairs found, and τ over steps.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"

namespace sar::gui {

/// Draws the history of the most recent steps.
void draw_plots_panel(const Rect& r, const Snapshot& s);

}  // namespace sar::gui
