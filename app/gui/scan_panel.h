#pragma once
/// ScanPanel: the depth-derived laser scan as a polar fan (robot at the bottom, forward up) with
/// its 11 sector means drawn as arcs, and the proximity distance of the reward.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"

namespace sar::gui {

/// Draws the scan of the last frame.
void draw_scan_panel(const Rect& r, const Snapshot& s, const UiContext& ui);

}  // namespace sar::gui
