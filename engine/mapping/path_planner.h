#pragma once
/// PathPlanner: A* (and its goal-less Dijkstra sweep) over a Costmap inflated by the robot's
/// radius, for the frontier agent (docs/architecture.md §9).
///
/// - Obstacles are the map's Lethal cells, remembered: each search first adds every cell that is
///   Lethal now, and a remembered cell stays an obstacle until reset() even when a later scan
///   clears it. The Kinect reads a wall nearer than range_min as "no return", and the costmap
///   then clears straight through the wall (costmap.h); a planner that forgot would plan through.
/// - Clearance = distance between a cell's centre and the nearest obstacle cell's centre. A cell
///   is traversable when it is Free in the map (Unknown is not: what lies there is unknown, and
///   the robot would drive blind) and its clearance is at least inflated_radius() =
///   robot_radius + inflation_margin (the margin covers the half-cell error of the grid).
/// - 8-connected moves of octile length; a move into a cell of clearance c costs its length times
///   1 + clearance_cost * (1 - (c - inflated_radius) / clearance_distance) while that factor is
///   above 1, so paths keep off walls where there is room. The A* heuristic is the octile
///   distance, admissible under this cost.
/// - A start inside the inflated zone (after a bump) may leave it through known, non-obstacle
///   cells of strictly growing clearance, at a higher cost; no other move enters the zone.
///
/// Buffers are sized once for the grid and stamped per search (no clearing); a search allocates
/// nothing but the returned path, and its open list when that outgrows every earlier one.
/// Remembering a new obstacle updates the clearance of the disc around it only.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/mapping/costmap.h"
#include "engine/mapping/grid_geometry.h"

namespace sar::mapping {

/// Inflation and cost settings of the planner.
struct PlannerParams {
  double robot_radius = 0.176;      ///< m
  double inflation_margin = 0.08;   ///< m added to robot_radius
  double clearance_distance = 0.3;  ///< m beyond inflated_radius over which closeness costs extra
  double clearance_cost = 2.0;      ///< extra cost factor at inflated_radius (0 = shortest paths)
};

/// A planned path.
struct Path {
  std::vector<Eigen::Vector2i> cells;  ///< start to goal, both included
  double cost = 0.0;                   ///< the planner's cost, m-equivalent
  double length = 0.0;                 ///< geometric length, m
};

/// A* on an inflated, remembered obstacle grid. One planner per map (same grid).
class PathPlanner {
 public:
  /// A planner for maps on geometry.
  PathPlanner(const GridGeometry& geometry, const PlannerParams& params);

  /// Forgets every remembered obstacle (a new episode).
  void reset();
  /// Remembers every cell that is Lethal in map (called by each search): a pass over the map,
  /// skipped when the map has not changed since the last one (same epoch and version).
  void remember_obstacles(const Costmap& map);
  /// Remembers cell (x, y) as an obstacle (e.g. where a bumper was pressed); off-grid cells are
  /// ignored.
  void add_obstacle(int x, int y);

  /// The cell layout.
  const GridGeometry& geometry() const { return geometry_; }
  /// robot_radius + inflation_margin, m.
  double inflated_radius() const { return inflated_; }
  /// m from cell (x, y)'s centre to the nearest remembered obstacle's, capped at
  /// inflated_radius() + clearance_distance.
  double clearance(int x, int y) const { return clearance_[index(x, y)]; }
  /// True when cell (x, y) is a remembered obstacle.
  bool is_obstacle(int x, int y) const { return clearance(x, y) == 0.0; }
  /// True when cell (x, y) is Free in map and at least inflated_radius() from every obstacle.
  bool traversable(const Costmap& map, int x, int y) const;

  /// The least-cost path from start to goal, or nullopt when goal is off the grid, not
  /// traversable, or not reachable. start == goal gives a one-cell path.
  std::optional<Path> plan(const Costmap& map, const Eigen::Vector2i& start,
                           const Eigen::Vector2i& goal);
  /// Dijkstra from start over everything reachable; then cost_to() and path_to() read it.
  void sweep(const Costmap& map, const Eigen::Vector2i& start);
  /// Cost of the least-cost path from the last search's start (infinity when not reached; after
  /// plan(), only cells that search settled are final).
  double cost_to(const Eigen::Vector2i& cell) const;
  /// The path from the last search's start to cell, or nullopt when it was not reached.
  std::optional<Path> path_to(const Eigen::Vector2i& cell) const;

  /// True when every cell the segment a-b passes (sampled every half cell) is on the grid, has
  /// clearance >= min_clearance, and, unless allow_unknown, is Free in map.
  bool segment_clear(const Costmap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     double min_clearance, bool allow_unknown) const;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(geometry_.index(x, y)); }
  /// A* from start; goal < 0 runs a full Dijkstra sweep.
  bool search(const Costmap& map, const Eigen::Vector2i& start, int goal);
  /// Cost factor of a move into cell i (>= 1).
  double cost_factor(std::size_t i) const;

  GridGeometry geometry_;
  PlannerParams params_;
  double inflated_ = 0.0;
  double cap_ = 0.0;               // clearance cap
  std::vector<double> clearance_;  // per cell
  struct DiscCell {
    int dx, dy;
    double distance;
  };
  std::vector<DiscCell> disc_;  // cells within cap_ of a cell, and how far
  std::vector<double> g_;       // cost from start, valid where stamp_ == search_
  std::vector<int> parent_;
  std::vector<std::uint32_t> stamp_;          // search in which g_ was set
  std::vector<std::uint32_t> closed_;         // search in which the cell was settled
  std::vector<std::pair<double, int>> open_;  // binary heap (f, cell)
  std::uint32_t search_ = 0;
  int start_ = -1;
  std::uint64_t remembered_epoch_ = 0;    // the map epoch and version of the last
  std::uint64_t remembered_version_ = 0;  // remember_obstacles pass (epoch 0: none)
};

}  // namespace sar::mapping
