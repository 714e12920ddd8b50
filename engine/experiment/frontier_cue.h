#pragma once
/// FrontierCue: which way the nearest frontier lies through the known free space — the three
/// state inputs of learning.frontier_cue (docs/architecture.md §11, departure 10).
///
/// The paper's state sees the map only through the 10 × 10 m exploration grid that moves with
/// the robot; once the space around it is explored, every input reads the same in every
/// direction and the agent has nothing to steer by (measured circling an explored
/// room). The cue is what a frontier planner knows, reduced to a direction:
///
/// - A Dijkstra search (8-connected, octile steps) from the robot's cell over passable cells:
///   Free in the cost-map, and no Lethal cell at any of 16 probes on the circles of the robot's
///   radius and half of it (off the map counts as Lethal). Cells within `free_start` of the
///   robot need only be Free, so that a robot pressed against a wall (after a bump) can leave.
/// - It stops at the first cell it settles that is a frontier — Free with an Unknown edge
///   neighbour (FrontierFinder::is_frontier) and at least two more such cells among its eight
///   neighbours (a speck is no frontier) — at least `min_distance` from the robot (the ring the
///   footprint clearing leaves around the robot is no goal), or at `max_distance` of path.
/// - The reading is the bearing, relative to the robot's heading, of the path's waypoint
///   `lookahead` metres along it (the frontier itself when nearer), and the path's length.
///
/// Inputs: sin(bearing), cos(bearing), min(distance / max_distance, 1); with no frontier within
/// reach, 0, 0, 1. The cost is the explored area nearer than the nearest frontier, not the map;
/// buffers are sized once for the grid and stamped per search.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/core/pose2.h"
#include "engine/mapping/costmap.h"

namespace sar::experiment {

/// One reading of the cue.
struct CueReading {
  bool found = false;     ///< a frontier lies within max_distance of path
  double bearing = 0.0;   ///< rad, of the waypoint, counter-clockwise from the robot's heading
  double distance = 0.0;  ///< m, path length to the frontier cell (0 when not found)
  Eigen::Vector2d frontier{0.0, 0.0};  ///< the frontier cell's centre, world m (when found)
  Eigen::Vector2d waypoint{0.0, 0.0};  ///< the waypoint's centre, world m (when found)
};

/// Settings of the search.
struct CueParams {
  double robot_radius = 0.176;  ///< m: the probe circle
  double min_distance = 0.5;    ///< m from the robot: nearer frontier cells are no goal
  double free_start = 0.3;      ///< m from the robot within which Free is enough
  double lookahead = 1.0;       ///< m of path to the waypoint
  double max_distance = 20.0;   ///< m of path searched; also the distance input's scale
};

/// The search, with its buffers; one per cost-map (same grid).
class FrontierCue {
 public:
  /// The state inputs the cue adds.
  static constexpr int kInputs = 3;

  FrontierCue(const mapping::GridGeometry& geometry, const CueParams& params = {});

  /// Searches map from pose.
  CueReading read(const mapping::Costmap& map, const Pose2& pose);
  /// The three inputs of a reading.
  static std::array<double, kInputs> inputs(const CueReading& r, const CueParams& params);
  const CueParams& params() const { return params_; }
  /// Cells the last read() settled (its cost).
  int settled() const { return settled_; }

 private:
  bool passable(const mapping::Costmap& map, int x, int y) const;
  bool frontier(const mapping::Costmap& map, int x, int y) const;

  mapping::GridGeometry geometry_;
  CueParams params_;
  std::vector<Eigen::Vector2i> probes_;
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> closed_;
  std::vector<std::pair<float, int>> open_;
  std::uint32_t search_ = 0;
  int settled_ = 0;
};

}  // namespace sar::experiment
