#pragma once
/// QValuesPanel: the last decision — the 8 network outputs as bars (the victim output against its
/// 0.5 threshold), the Boltzmann probabilities of the 7 motions at the τ used, the chosen action
/// highlighted. In tabular mode: the table's 3 actions.

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"

namespace sar::gui {

/// Draws the decision of the last step.
void draw_qvalues_panel(const Rect& r, const Snapshot& s);

}  // namespace sar::gui
