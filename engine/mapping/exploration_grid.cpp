#include "engine/mapping/exploration_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "engine/core/error.h"

namespace sar::mapping {
namespace {

/// [a, b) ∩ [lo, hi), empty ranges as (x, x).
std::pair<int, int> intersect(std::pair<int, int> r, std::pair<int, int> limit) {
  const int a = std::max(r.first, limit.first);
  return {a, std::max(a, std::min(r.second, limit.second))};
}

}  // namespace

ExplorationGrid::ExplorationGrid(const MappingConfig& config) : cell_size_(config.grid_cell_size) {
  if (config.grid_cells != kCells)
    throw InputError("mapping.grid_cells must be " + std::to_string(kCells) +
                     " (the state vector holds 8 exploring and 16 sensing cells), got " +
                     std::to_string(config.grid_cells));
  if (!(cell_size_ > 0.0) || !std::isfinite(cell_size_))
    throw InputError("mapping.grid_cell_size must be a positive number, got " +
                     std::to_string(cell_size_));
}

Eigen::AlignedBox2d ExplorationGrid::cell_box(const Eigen::Vector2d& robot,
                                              GridCellRef cell) const {
  const double half = 0.5 * kCells * cell_size_;
  const Eigen::Vector2d lo(robot.x() - half + cell.col * cell_size_,
                           robot.y() + half - (cell.row + 1) * cell_size_);
  return {lo, lo + Eigen::Vector2d(cell_size_, cell_size_)};
}

ExplorationGridState ExplorationGrid::compute(const Costmap& map, const Eigen::AlignedBox2d& bounds,
                                              const Eigen::Vector2d& robot) const {
  return compute(map.geometry(), map.data(), bounds, robot);
}

ExplorationGridState ExplorationGrid::compute(const GridGeometry& g, const std::uint8_t* cells,
                                              const Eigen::AlignedBox2d& bounds,
                                              const Eigen::Vector2d& robot) const {
  assert(robot.allFinite());
  // Map cells whose centres lie in the world's bounds.
  const auto in_x = g.columns_between(bounds.min().x(), bounds.max().x());
  const auto in_y = g.rows_between(bounds.min().y(), bounds.max().y());

  // Column / row ranges of each grid column / row, computed from shared edges so that every map
  // cell falls in exactly one grid cell.
  const double half = 0.5 * kCells * cell_size_;
  std::array<std::pair<int, int>, kCells> cols{};
  std::array<std::pair<int, int>, kCells> rows{};
  for (int k = 0; k < kCells; ++k) {
    const double west = robot.x() - half + k * cell_size_;
    const double north = robot.y() + half - k * cell_size_;
    cols[static_cast<std::size_t>(k)] = intersect(g.columns_between(west, west + cell_size_), in_x);
    rows[static_cast<std::size_t>(k)] = intersect(g.rows_between(north - cell_size_, north), in_y);
  }

  const auto unknown_of = [&](GridCellRef c, int& counted) {
    const auto [x0, x1] = cols[static_cast<std::size_t>(c.col)];
    const auto [y0, y1] = rows[static_cast<std::size_t>(c.row)];
    counted = (x1 - x0) * (y1 - y0);
    int unknown = 0;
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* row = cells + static_cast<std::ptrdiff_t>(y) * g.width;
      for (int x = x0; x < x1; ++x) unknown += row[x] == Costmap::kUnknown;
    }
    return unknown;
  };

  const double cell_area_m2 = g.resolution * g.resolution;
  ExplorationGridState s;
  int total = 0;
  for (std::size_t i = 0; i < kExploringRing.size(); ++i) {
    int counted = 0;
    const int unknown = unknown_of(kExploringRing[i], counted);
    s.exploring[i] = counted > 0 ? static_cast<double>(unknown) / counted : 0.0;
    total += unknown;
  }
  s.exploring_unknown_area = total * cell_area_m2;
  total = 0;
  for (std::size_t i = 0; i < kSensingRing.size(); ++i) {
    int counted = 0;
    const int unknown = unknown_of(kSensingRing[i], counted);
    s.sensing[i] = counted > 0 ? static_cast<double>(unknown) / counted : 0.0;
    total += unknown;
  }
  s.sensing_unknown_area = total * cell_area_m2;
  return s;
}

}  // namespace sar::mapping
