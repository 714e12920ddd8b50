#pragma once
/// DetectionsPanel: the last step's action, bumpers and reward, the tags and pairs in view, the
/// pairs found this episode and, for an agent with one, the victim classifier's record.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"

namespace sar::gui {

/// Draws what the robot did and saw in the last step.
void draw_detections_panel(const Rect& r, const Snapshot& s, const UiContext& ui);

}  // namespace sar::gui
