#pragma once
/// Layout: where every panel sits, from the display size (a fixed arrangement that scales).

namespace sar::gui {

/// A panel's rectangle in display pixels.
struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

/// The panels' rectangles.
struct Layout {
  Rect controls, qvalues;        ///< left column
  Rect view3d, plots;            ///< middle column
  Rect kinect;                   ///< right column, top
  Rect costmap, scan;            ///< right column, middle row
  Rect exploration, detections;  ///< right column, bottom row
  Rect status;                   ///< bottom strip
};

/// The layout for a width x height display (designed at 1280 x 800, proportional otherwise).
Layout layout_for(float width, float height);

/// Begins a fixed panel window at r (ImGuiCond_Always: never moved, resized or saved).
bool begin_panel(const char* title, const Rect& r, int extra_flags = 0);

}  // namespace sar::gui
