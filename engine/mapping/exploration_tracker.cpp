#include "engine/mapping/exploration_tracker.h"

namespace sar::mapping {

ExplorationTracker::ExplorationTracker(const MappingConfig& config) : grid_(config) {}

void ExplorationTracker::reset() { has_previous_ = false; }

ExplorationStep ExplorationTracker::update(const Costmap& map, const Eigen::AlignedBox2d& bounds,
                                           const Eigen::Vector2d& robot) {
  ExplorationStep step;
  step.state = grid_.compute(map, bounds, robot);
  // A map on another grid than the last one starts over, like a reset.
  if (has_previous_ && previous_geometry_ == map.geometry()) {
    const ExplorationGridState before =
        grid_.compute(previous_geometry_, previous_cells_.data(), bounds, robot);
    const double area = grid_.cell_area();
    step.exploring_decrease =
        (before.exploring_unknown_area - step.state.exploring_unknown_area) / area;
    step.sensing_increase =
        (before.sensing_unknown_area - previous_state_.sensing_unknown_area) / area;
  }
  resume(map, step.state);
  return step;
}

void ExplorationTracker::resume(const Costmap& map, const ExplorationGridState& state) {
  const std::vector<int>& changes = map.changes();
  if (previous_epoch_ == map.epoch() && previous_geometry_ == map.geometry() &&
      previous_seen_ <= changes.size()) {
    // Only the cells whose known-ness changed since: copy their values now.
    const std::uint8_t* cells = map.data();
    for (std::size_t k = previous_seen_; k < changes.size(); ++k) {
      const int c = changes[k] >= 0 ? changes[k] : ~changes[k];
      previous_cells_[static_cast<std::size_t>(c)] = cells[c];
    }
  } else {
    // assign() reuses the buffer: no allocation after the first update on a grid this size.
    previous_geometry_ = map.geometry();
    previous_cells_.assign(map.data(), map.data() + map.geometry().cells());
    previous_epoch_ = map.epoch();
  }
  previous_seen_ = changes.size();
  previous_state_ = state;
  has_previous_ = true;
}

}  // namespace sar::mapping
