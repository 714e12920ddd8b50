#pragma once
/// GroundTruth: the world's free space rasterised on the costmap's grid, and coverage
/// (docs/architecture.md §9).
///
/// A cell is free space when its centre lies inside the world's bounds and inside no obstacle, and
/// it is reachable from the cell of the world's start by a 4-connected flood fill through such
/// cells: the inside of walls and any region closed off from the start do not count.
///
/// Coverage = known cells (Free or Lethal) that are free space ÷ free-space cells. A lethal mark
/// lands on the cell holding the hit point, whose centre may lie inside the obstacle; such cells
/// are not free space and do not count, so a perfectly observed room reaches 1.
///
/// The count follows the map incrementally: it remembers the map's epoch and how much of its
/// change journal (costmap.h) it has read, and adds up only the journal entries since, so a
/// step's coverage costs the cells that step's scans revealed, not a pass over the map. A map in
/// another epoch (a new episode, assign(), another map) is counted in full once. The memory is
/// mutable state behind const: one GroundTruth must not be asked about maps from two threads at
/// once.

#include <cstdint>
#include <vector>

#include "engine/mapping/costmap.h"
#include "engine/mapping/grid_geometry.h"
#include "engine/world/world.h"

namespace sar::mapping {

/// Which cells of a grid are reachable free space of a world.
class GroundTruth {
 public:
  /// Rasterises world's free space on geometry.
  GroundTruth(const world::World& world, const GridGeometry& geometry);
  /// Rasterises world's free space on the grid of map.
  GroundTruth(const world::World& world, const Costmap& map);

  /// The cell layout (the costmap's).
  const GridGeometry& geometry() const { return geometry_; }
  /// True when cell (x, y), which must be on the grid, is reachable free space.
  bool is_free(int x, int y) const;
  /// Number of free-space cells (0 when the start is not in free space).
  int free_cells() const { return free_cells_; }
  /// Free-space area, m².
  double free_area() const;
  /// The free-space mask, row-major like Costmap::data(): 1 = free space, 0 = not.
  const std::uint8_t* mask() const { return free_.data(); }

  /// Free-space cells that map knows (Free or Lethal); map must be on the same grid.
  int known_free_cells(const Costmap& map) const;
  /// The same by a full pass over both grids (what known_free_cells keeps up incrementally).
  int count_known_free_cells(const Costmap& map) const;
  /// known_free_cells ÷ free_cells, in [0, 1]; 0 when there is no free space.
  double coverage(const Costmap& map) const;

 private:
  GridGeometry geometry_;
  std::vector<std::uint8_t> free_;
  int free_cells_ = 0;
  struct Count {
    std::uint64_t epoch = 0;  // the map epoch counted (0: none; epochs start at 1)
    std::size_t seen = 0;     // journal entries of that epoch already added
    int known = 0;            // known free-space cells after them
  };
  mutable Count count_;
};

}  // namespace sar::mapping
