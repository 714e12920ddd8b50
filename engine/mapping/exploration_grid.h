#pragma once
/// ExplorationGrid: the paper's 5 × 5 grid of 2 × 2 m cells around the robot (§III.IV;
/// docs/architecture.md §6).
///
/// The grid is axis-aligned with the world and centred on the robot: its centre cell spans
/// robot ± cell_size / 2. Grid cells are named (row, col), row 0 the northern row (largest y),
/// col 0 the western column (smallest x). A costmap cell belongs to the grid cell holding its
/// centre (half-open, west/south edges included); it counts only when its centre also lies inside
/// the world's bounds, so map cells outside the world are neither unexplored nor counted at all.
///
/// Per ring cell: unexplored fraction = Unknown costmap cells ÷ counted costmap cells, 0 for a
/// grid cell wholly outside the world. The centre cell (the robot's own) is not an input. Note
/// that obstacle interiors are inside the world and are never observed: they stay unexplored.
///
/// Ring order, row-major from the north-west corner, skipping inner cells:
///
///     sensing:   0  1  2  3  4        exploring:   .  .  .  .  .
///                5  .  .  .  6                     .  0  1  2  .
///                7  .  .  .  8                     .  3  R  4  .
///                9  .  .  .  10                    .  5  6  7  .
///                11 12 13 14 15                    .  .  .  .  .

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/config/config.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/grid_geometry.h"

namespace sar::mapping {

/// A cell of the exploration grid: row 0 = north, col 0 = west.
struct GridCellRef {
  int row = 0;
  int col = 0;
};

/// The exploring ring's cells in input order (state indices 14–21).
inline constexpr std::array<GridCellRef, 8> kExploringRing{
    {{1, 1}, {1, 2}, {1, 3}, {2, 1}, {2, 3}, {3, 1}, {3, 2}, {3, 3}}};

/// The sensing ring's cells in input order (state indices 22–37).
inline constexpr std::array<GridCellRef, 16> kSensingRing{{{0, 0},
                                                           {0, 1},
                                                           {0, 2},
                                                           {0, 3},
                                                           {0, 4},
                                                           {1, 0},
                                                           {1, 4},
                                                           {2, 0},
                                                           {2, 4},
                                                           {3, 0},
                                                           {3, 4},
                                                           {4, 0},
                                                           {4, 1},
                                                           {4, 2},
                                                           {4, 3},
                                                           {4, 4}}};

/// The exploration grid read from a costmap at one robot position.
struct ExplorationGridState {
  std::array<double, 8> exploring{};    ///< unexplored fraction per exploring-ring cell, 0–1
  std::array<double, 16> sensing{};     ///< unexplored fraction per sensing-ring cell, 0–1
  double exploring_unknown_area = 0.0;  ///< unknown area in the exploring ring, m²
  double sensing_unknown_area = 0.0;    ///< unknown area in the sensing ring, m²
};

/// Reads the exploration grid's inputs off a costmap.
class ExplorationGrid {
 public:
  /// Cell size from config; grid_cells must be 5 (the state layout, docs/architecture.md §6).
  explicit ExplorationGrid(const MappingConfig& config);

  /// The grid's rings for a robot at robot, counting only map cells whose centres are in bounds.
  ExplorationGridState compute(const Costmap& map, const Eigen::AlignedBox2d& bounds,
                               const Eigen::Vector2d& robot) const;
  /// The same on raw costmap cells laid out by geometry (Costmap::data() or a copy of it).
  ExplorationGridState compute(const GridGeometry& geometry, const std::uint8_t* cells,
                               const Eigen::AlignedBox2d& bounds,
                               const Eigen::Vector2d& robot) const;
  /// The world rectangle of grid cell (row, col) for a robot at robot.
  Eigen::AlignedBox2d cell_box(const Eigen::Vector2d& robot, GridCellRef cell) const;
  /// Side of one grid cell, m.
  double cell_size() const { return cell_size_; }
  /// Area of one grid cell, m² (the unit of the deltas, state indices 40–41).
  double cell_area() const { return cell_size_ * cell_size_; }

  /// Cells per side of the grid.
  static constexpr int kCells = 5;

 private:
  double cell_size_;
};

}  // namespace sar::mapping
