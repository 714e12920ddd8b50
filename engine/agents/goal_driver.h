#pragma once
/// GoalDriver: drives the RL agent's seven discrete actions along a planned path to a goal cell —
/// the motion half of the map-based agents (frontier, frontier-search, the searcher), which
/// decide where to go and leave the driving to it.
///
/// Every step: prepare() (the planner on the map's grid, the cells beyond a pressed bumper made
/// obstacles, the map's obstacles remembered), then plan with planner() and steer() along the
/// path: the waypoint is the farthest path cell within frontier.lookahead of path length that the
/// robot sees in a straight, clear line. A heading error above frontier.heading_tolerance turns by
/// the nearest of ±π/12, ±π/6, ±π/3; otherwise Forward (0.5 m) when that stretch keeps clear of
/// obstacles, else the turn nearest the waypoint after which it does (and Forward next step if it
/// is still clear); where none does, the same with only the robot's radius and one cell kept
/// clear. The driver never writes the costmap.

#include <vector>

#include <Eigen/Core>
#include <optional>

#include "engine/config/config.h"
#include "engine/core/pose2.h"
#include "engine/mapping/costmap.h"
#include "engine/mapping/path_planner.h"
#include "engine/sensors/observation.h"
#include "engine/sim/action.h"

namespace sar::agents {

class GoalDriver {
 public:
  /// Reads config.frontier (planner and steering), the robot radius and the forward distance.
  explicit GoalDriver(const Config& config);

  /// A new episode: the planner forgets the bumps, no forward is owed.
  void reset();
  /// Before planning on this step's map: builds the planner when the grid changed, makes the
  /// cells beyond a pressed bumper obstacles, remembers the map's obstacles. True when a bumper
  /// was pressed during the step.
  bool prepare(const mapping::Costmap& map, const sensors::Observation& obs);
  /// The planner on the map prepare() last saw (prepare() first).
  mapping::PathPlanner& planner() { return *planner_; }
  const mapping::PathPlanner& planner() const { return *planner_; }
  /// The action that follows path (start cell first) from pose.
  sim::Action steer(const mapping::Costmap& map, const Pose2& pose,
                    const std::vector<Eigen::Vector2i>& path);
  /// Forgets a forward owed after a fallback turn (the goal changed).
  void release() { commit_forward_ = false; }

  /// What the driver remembers of an episode: the forward owed, and the planner's remembered
  /// obstacles (map cells, bumps included; the rest of the planner is rebuilt from them).
  struct Memory {
    bool commit_forward = false;
    bool commit_tight = false;
    std::vector<int> obstacles;  ///< cell indices (y * width + x), ascending
  };
  Memory memory() const;
  /// Continues memory on map (as after reset(), then the steps that made it); false, changing
  /// nothing, when an obstacle is not a cell of the map or the indices are not ascending.
  bool restore(const Memory& memory, const mapping::Costmap& map);

 private:
  /// The planner for maps on geometry, built when there is none for it.
  void plan_on(const mapping::GridGeometry& geometry);
  void mark_bumps(const Pose2& pose, const sim::Bumps& bumps);
  /// Forward from pose at yaw keeps clear of obstacles: by the inflated radius, or (tight) by the
  /// robot's radius and one cell; never nearer than the robot already is.
  bool forward_clear(const mapping::Costmap& map, const Pose2& pose, double yaw, bool tight) const;

  Config config_;
  std::optional<mapping::PathPlanner> planner_;
  bool commit_forward_ = false;  ///< the last turn was the fallback: go forward if still clear
  bool commit_tight_ = false;    ///< ... by the tight clearance
};

/// The turn of the action set whose angle is nearest to `angle` (rad, left positive).
sim::Action nearest_turn(double angle);

}  // namespace sar::agents
