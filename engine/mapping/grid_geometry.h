#pragma once
/// GridGeometry: the cell layout shared by the costmap, the ground truth and the exploration grid.
///
/// Cell (x, y) is the half-open square origin + [x, x + 1) * resolution by origin + [y, y + 1) *
/// resolution: x grows east, y grows north, and index(x, y) = y * width + x (row 0 is the south
/// edge). A point belongs to the cell whose square holds it; a cell "lies inside" a region when its
/// centre does.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/core/error.h"
#include "engine/core/resource_limits.h"

namespace sar::mapping {

/// Origin, resolution and size of a row-major grid of square cells.
struct GridGeometry {
  Eigen::Vector2d origin{0.0, 0.0};  ///< world position of cell (0, 0)'s south-west corner, m
  double resolution = 0.05;          ///< cell side, m
  int width = 0;                     ///< cells along x
  int height = 0;                    ///< cells along y

  /// The grid with its origin at box.min() and ceil(extent / resolution) cells each way, so that it
  /// covers the box (an extent within 1e-9 cells of a whole number is taken as that number).
  static GridGeometry spanning(const Eigen::AlignedBox2d& box, double resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
      throw LogicError("grid: resolution must be a positive number, got " +
                       std::to_string(resolution));
    if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite())
      throw LogicError("grid: the box to span is empty or not finite");
    const Eigen::Vector2d cells = box.sizes() / resolution;
    // Scenes are checked against kMaxMapCells when loaded (check_run_fits); this keeps the
    // int arithmetic below from overflowing for any caller.
    if (!(cells.x() * cells.y() <= static_cast<double>(kMaxMapCells)))
      throw InputError("grid: " + std::to_string(cells.x()) + " x " + std::to_string(cells.y()) +
                       " cells is more than the " + std::to_string(kMaxMapCells) +
                       " a map may have");
    GridGeometry g;
    g.origin = box.min();
    g.resolution = resolution;
    g.width = std::max(1, static_cast<int>(std::ceil(cells.x() - 1e-9)));
    g.height = std::max(1, static_cast<int>(std::ceil(cells.y() - 1e-9)));
    return g;
  }

  /// Number of cells.
  int cells() const { return width * height; }
  /// True when (x, y) is a cell of the grid.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  /// Row-major index of cell (x, y).
  int index(int x, int y) const { return y * width + x; }
  /// The cell holding world point p, or nullopt when p is off the grid.
  std::optional<Eigen::Vector2i> world_to_cell(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d g = (p - origin) / resolution;
    if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < width && g.y() < height)) return std::nullopt;
    return Eigen::Vector2i(static_cast<int>(g.x()), static_cast<int>(g.y()));
  }
  /// World position of the centre of cell (x, y).
  Eigen::Vector2d cell_center(int x, int y) const {
    return origin + resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
  }
  /// Half-open range [first, last) of the columns whose centres have lo <= x < hi, clamped to the
  /// grid.
  std::pair<int, int> columns_between(double lo, double hi) const {
    return centres_between(lo - origin.x(), hi - origin.x(), width);
  }
  /// Half-open range [first, last) of the rows whose centres have lo <= y < hi, clamped to the
  /// grid.
  std::pair<int, int> rows_between(double lo, double hi) const {
    return centres_between(lo - origin.y(), hi - origin.y(), height);
  }
  /// True when the two grids have the same cells.
  bool operator==(const GridGeometry& o) const {
    return origin == o.origin && resolution == o.resolution && width == o.width &&
           height == o.height;
  }

 private:
  /// Cells k of [0, n) with lo <= (k + 0.5) * resolution < hi, offsets relative to the origin.
  std::pair<int, int> centres_between(double lo, double hi, int n) const {
    const auto first_at_or_above = [&](double v) {
      const double k = std::ceil(v / resolution - 0.5);
      return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(n)));
    };
    const int a = first_at_or_above(lo);
    return {a, std::max(a, first_at_or_above(hi))};
  }
};

}  // namespace sar::mapping
