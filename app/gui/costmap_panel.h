#pragma once
/// CostmapPanel: the cost-map (unknown / free / lethal, north up) with the robot, its trail and
/// the outline of the 5 x 5 exploration grid around it.

#include <vector>

#include "app/gui/layout.h"
#include "app/gui/row_tracker.h"
#include "app/gui/snapshot.h"
#include "app/gui/ui_context.h"
#include "engine/mapping/exploration_grid.h"
#include "render/texture2d.h"

namespace sar::gui {

/// The cost-map image; needs the UI's GL context current.
class CostmapPanel {
 public:
  explicit CostmapPanel(const UiContext& ui);
  /// Brings the texture up to date with the snapshot. GuiApp calls it before any drawing: an
  /// upload after GL work was queued waits for that work (llvmpipe).
  void update_texture(const Snapshot& s, UiContext& ui);
  void draw(const Rect& r, const Snapshot& s, UiContext& ui);

 private:
  void upload(const Snapshot& s);

  mapping::ExplorationGrid grid_;
  render::Texture2D texture_;
  std::vector<std::uint8_t> rgb_;
  RowTracker rows_;                        ///< the map's rows as last uploaded
  std::vector<Eigen::Vector2i> frontier_;  ///< the frontier cells as last uploaded
  std::uint64_t version_ = 0;
};

}  // namespace sar::gui
