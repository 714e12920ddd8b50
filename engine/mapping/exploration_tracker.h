#pragma once
/// ExplorationTracker: the exploration grid between consecutive steps, and the paper's two deltas
/// (§III.IV; state indices 40–41 and the exploration reward, docs/architecture.md §6, §7).
///
/// The paper rewards "the decrease in unexplored cells in the exploring grid" (the robot cleared
/// what is within laser range) and "the increase in unexplored cells in the sensing grid" (the
/// robot moved into a new area). The grid moves with the robot, so each delta is taken with one
/// thing held fixed. With M_t the map after step t's scans, p_t the robot's position, U_E / U_S
/// the unknown area of the exploring / sensing ring and A one grid cell's area (4 m²):
///
///   exploring_decrease = [U_E(M_{t-1}, p_t) - U_E(M_t, p_t)] / A
///       the unknown area this step's scans cleared inside the exploring ring at the new position
///       (never negative while the map only gains knowledge, so reset the tracker with the map;
///       a turn on the spot earns it too);
///   sensing_increase   = [U_S(M_{t-1}, p_t) - U_S(M_{t-1}, p_{t-1})] / A
///       how much more unknown the sensing ring holds after the move, read on the map from before
///       the step so that sensing cannot change it: positive when moving toward unknown space,
///       negative when retreating into explored space (or toward the world's edge, where the ring
///       leaves the world), 0 for a turn on the spot.
///
/// The first update after construction or reset() has no previous step: both deltas are 0.
/// The tracker keeps the known-ness of the last map it saw, cell for cell (no allocation after the
/// first update on a grid this size). It follows the map through the map's change journal
/// (costmap.h): an update copies only the cells whose known-ness changed since the last one, so
/// its cost is the exploration grid's window (three reads of 5 × 5 grid cells) plus the cells the
/// step revealed, whatever the map's size. A map in another epoch (reset, assign(), another map)
/// is copied in full once.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/config/config.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/exploration_grid.h"
#include "engine/mapping/grid_geometry.h"

namespace sar::mapping {

/// One step's exploration grid and deltas.
struct ExplorationStep {
  ExplorationGridState state;       ///< the grid on the current map at the current position
  double exploring_decrease = 0.0;  ///< grid cells' worth of unknown cleared in the exploring ring
  double sensing_increase = 0.0;    ///< grid cells' worth of unknown gained by the sensing ring
};

/// The exploration grid with the memory of the previous step that the deltas need.
class ExplorationTracker {
 public:
  /// Grid sizes from config (see ExplorationGrid).
  explicit ExplorationTracker(const MappingConfig& config);

  /// Forgets the previous step (a new episode): the next update's deltas are 0.
  void reset();
  /// Reads the grid on map (after this step's scans) at robot and the deltas since the last update.
  ExplorationStep update(const Costmap& map, const Eigen::AlignedBox2d& bounds,
                         const Eigen::Vector2d& robot);
  /// The memory update(map, ...) leaves when it returned a step with grid state `state`: how a
  /// resumed run continues (map and state as they were after that update).
  void resume(const Costmap& map, const ExplorationGridState& state);
  /// The grid it reads.
  const ExplorationGrid& grid() const { return grid_; }

 private:
  ExplorationGrid grid_;
  GridGeometry previous_geometry_;
  // The map at the last update: Unknown exactly where it was Unknown (a known cell's Free or
  // Lethal value may be stale, and the grid reads only known-ness).
  std::vector<std::uint8_t> previous_cells_;
  std::uint64_t previous_epoch_ = 0;  // the map epoch previous_cells_ follows (0: none)
  std::size_t previous_seen_ = 0;     // journal entries of that epoch already applied
  ExplorationGridState previous_state_;
  bool has_previous_ = false;
};

}  // namespace sar::mapping
