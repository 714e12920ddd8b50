#pragma once
/// CostmapPanel: the cost-map (unknown / free / lethal, north up) with the robot, its trail and
/// the outline of the 5 x 5 exploration grid around it.

#include <vector>

#include "app/gui/layout.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"
#include "engine/mapping/exploration_grid.h"
#include "render/texture2d.h"

namespace sar::gui {

/// The cost-map image; needs the UI's GL context current.
class CostmapPanel {
 public:
  explicit CostmapPanel(const UiContext& ui);
  void draw(const Rect& r, const Snapshot& s, UiContext& ui);

 private:
  void upload(const Snapshot& s);

  mapping::ExplorationGrid grid_;
  render::Texture2D texture_;
  std::vector<std::uint8_t> rgb_;
  std::uint64_t version_ = 0;
};

}  // namespace sar::gui
