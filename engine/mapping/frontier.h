#pragma once
/// FrontierFinder: the frontiers of a Costmap (Yamauchi 1997) — Free cells 4-adjacent to an
/// Unknown cell, grouped into 8-connected clusters, small clusters dropped.
///
/// The tests follow explore_lite's frontier_search: a cell's frontier test looks at its four
/// edge neighbours (a free cell touching unknown only at a corner is no frontier, which keeps the
/// one-cell gaps of a wall seen at a grazing angle from making frontiers), and frontier cells join
/// a cluster through all eight neighbours. The map is only read: unknown space stays unknown.
///
/// Each cluster gets a goal cell: the traversable cluster cell nearest the centroid or, when no
/// cluster cell is traversable (a frontier hugging a wall), the traversable cell nearest the
/// centroid within goal_search_radius of it. find() allocates only when the map holds more
/// frontier cells or clusters than any map before.

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "engine/mapping/costmap.h"
#include "engine/mapping/grid_geometry.h"

namespace sar::mapping {

/// One 8-connected cluster of frontier cells.
struct Frontier {
  int size = 0;                    ///< cells in the cluster
  Eigen::Vector2d centroid{0, 0};  ///< mean of the cells' centres, world m
  Eigen::Vector2i goal{-1, -1};    ///< where to drive to explore it (cell); valid when has_goal
  bool has_goal = false;           ///< false when no traversable cell lies near the cluster
  int first = 0;                   ///< its cells are FrontierFinder::cells()[first, first + size)
};

/// Settings of the frontier search.
struct FrontierParams {
  int min_cluster_size = 1;  ///< clusters with fewer cells are dropped
  double goal_search_radius =
      0.5;  ///< m around the centroid searched when no cluster cell is traversable
};

/// Finds and clusters the frontiers of a costmap, reusing its buffers from call to call.
class FrontierFinder {
 public:
  /// Says whether a cell may be a goal (the planner's traversability); cells are on the map.
  using Traversable = std::function<bool(int x, int y)>;

  /// A finder with these settings.
  explicit FrontierFinder(const FrontierParams& params = {});

  /// True when cell (x, y) of map is Free and one of its four edge neighbours is Unknown.
  static bool is_frontier(const Costmap& map, int x, int y);

  /// The clusters of map with at least min_cluster_size cells, in the row-major order of their
  /// first cell. Goals are chosen among cells traversable says yes to (any Free cell when it is
  /// empty). The result stays valid until the next call.
  const std::vector<Frontier>& find(const Costmap& map, const Traversable& traversable = {});

  /// The clusters of the last find().
  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  /// The cells of every kept cluster of the last find(), cluster by cluster.
  const std::vector<Eigen::Vector2i>& cells() const { return cells_; }
  /// Index into frontiers() of the kept cluster holding cell (x, y) in the last find(), or -1.
  int cluster_at(int x, int y) const;
  /// True when a cell of a kept cluster lies within radius (m) of cell c's centre.
  bool frontier_near(const Eigen::Vector2i& c, double radius) const;

  /// The settings.
  const FrontierParams& params() const { return params_; }

 private:
  void choose_goal(const Costmap& map, const Traversable& traversable, Frontier& f) const;

  FrontierParams params_;
  GridGeometry geometry_;
  std::vector<int> label_;              // per cell: cluster index, -1 = none (or a dropped cluster)
  std::vector<Eigen::Vector2i> cells_;  // kept clusters' cells, contiguous per cluster
  std::vector<Eigen::Vector2i> scratch_;
  std::vector<Frontier> frontiers_;
};

}  // namespace sar::mapping
