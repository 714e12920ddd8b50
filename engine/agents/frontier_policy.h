#pragma once
/// FrontierPolicy: the frontier exploration baseline (Yamauchi 1997, docs/architecture.md §9),
/// driven with the RL agent's own discrete actions so that step counts compare.
///
/// Every step, on the episode's costmap (PolicyInput::costmap) and pose:
/// 1. Frontiers: Free cells 4-adjacent to Unknown, in 8-connected clusters of at least
///    frontier.min_cluster_size cells, each with a traversable goal cell (mapping/frontier.h).
/// 2. Target rule: keep the current target while a frontier cell lies within
///    frontier.target_radius of the frontier cell it serves. Otherwise pick, by one Dijkstra sweep
///    from the robot on the inflated map (mapping/path_planner.h), the cluster with the least
///        path cost to its goal − frontier.size_weight × size × resolution
///    among the reachable, non-blacklisted clusters whose goal lies farther than
///    kMinGoalDistance from the robot (a frontier at the robot's feet lies in the Kinect's
///    blind range and is seen on a later approach); only when no other is left is such a near
///    one taken. With size_weight 0 (paper.yaml) the rule is "nearest by path cost". Only when
///    no cluster's own goal can be reached is a cluster whose goal the robot cannot reach (a
///    strip of free cells seen through a door, too thin to drive on) pursued, by the same rule,
///    through the reachable, traversable cell nearest it, within kApproachRadius: from there the
///    robot sees what lies beyond.
/// 3. A* to the target's goal every step (the map changes as the robot moves). The target is
///    blacklisted — its goal, with frontier.blacklist_radius, is never chosen again this episode —
///    when no path is left, when frontier.no_progress_steps steps in a row do not shorten the
///    path (counted on across a target let go and chosen again on the same step), when
///    frontier.bump_limit bumps happen on the way, or when the robot stands on it and it is
///    still a frontier.
/// 4. Following: the waypoint is the farthest path cell within frontier.lookahead of path length
///    that the robot sees in a straight, clear line. A heading error above
///    frontier.heading_tolerance turns by the nearest of ±π/12, ±π/6, ±π/3; otherwise Forward
///    (0.5 m) when that stretch keeps clear of obstacles, else the turn nearest the waypoint
///    after which it does.
/// 5. When frontiers are left but none can be pursued (each reached, unreachable or
///    blacklisted), and the map has grown by at least kRetryArea since they were last given up
///    on, the blacklist is cleared and every frontier tried again; if still none can be pursued,
///    the robot looks around: a full turn in place (kLooks L60 turns), a new target taken as soon
///    as one appears. done() turns true only on a step that finds no target when no frontier is
///    left at all, or when the last look and retry found none to pursue and the map has not grown
///    since (each retry needs the map to grow, so this ends). That step turns in place (a last
///    look, L60) and the episode loop stops. The first time frontiers are given up on in an
///    episode, it retries and looks whatever the map's growth: a start facing a wall inside the
///    Kinect's 0.45 m blind zone (nothing known but the footprint) looks around first.
///
/// A bumper press also makes the cells just beyond the pressed arc obstacles for the planner.
/// The policy never writes the costmap: unknown space stays unknown.
///
/// frontier-search (the exhaustive search baseline) is the same explorer on the searched area
/// (PolicyInput::searched: what the scans saw within frontier.search_range, a victim tag's decode
/// range): its frontiers are the Free cells of that area 4-adjacent to cells not seen from so
/// near, so it ends only when every reachable place has been seen from within the range. It
/// plans and steers on the episode's map, as frontier does.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/agents/goal_driver.h"
#include "engine/agents/policy.h"
#include "engine/config/config.h"
#include "engine/mapping/frontier.h"
#include "engine/mapping/path_planner.h"

namespace sar::agents {

/// The frontier explorer. One per episode runner; it builds its planner on the first map it sees.
class FrontierPolicy : public Policy {
 public:
  /// A goal nearer than this (m) to the robot is taken only when no other target is left.
  static constexpr double kMinGoalDistance = 0.6;

  /// Reads config.frontier, the robot radius and the forward distance; `search`: frontier-search.
  explicit FrontierPolicy(const Config& config, bool search = false);

  const char* name() const override { return search_ ? "frontier-search" : "frontier"; }
  double search_range() const override { return search_ ? params_.search_range : 0.0; }
  /// Needs input.costmap (and input.searched for frontier-search); throws sar::Error without.
  Choice choose(const PolicyInput& input, std::mt19937_64& rng) override;
  void reset_episode() override;
  bool done() const override { return done_; }

  /// The frontier being explored.
  struct Target {
    Eigen::Vector2i goal{-1, -1};  ///< goal cell
    Eigen::Vector2i aim{-1, -1};   ///< the frontier cell it serves (goal, or the nearest one)
    double last_cost = 0.0;        ///< path cost at the previous step
    int stalled = 0;               ///< steps in a row without progress
    int bumps = 0;                 ///< bumps while pursuing it
  };

  /// The current target, if any.
  const std::optional<Target>& target() const { return target_; }
  /// The path followed this step (empty when none).
  const std::vector<Eigen::Vector2i>& path() const { return path_; }
  /// Goals of blacklisted frontiers, in order.
  const std::vector<Eigen::Vector2i>& blacklist() const { return blacklist_; }
  /// The frontier search of this step.
  const mapping::FrontierFinder& frontiers() const { return finder_; }

 private:
  bool blacklisted(const Eigen::Vector2i& goal) const;
  /// The path to the current target, or to the next one that can be pursued (blacklisting those
  /// that cannot); none when no frontier can be pursued now.
  std::optional<mapping::Path> pursue(const mapping::Costmap& map, const Eigen::Vector2i& robot,
                                      const Pose2& pose);
  /// The reachable, traversable cell nearest cluster f (within kApproachRadius of one of its
  /// cells; the cheaper of equally near ones), for a cluster whose own goal the robot cannot
  /// reach: going there, it sees more of what lies beyond. Reads the last sweep.
  struct Approach {
    Eigen::Vector2i goal;  ///< where to drive
    Eigen::Vector2i aim;   ///< the frontier cell it is for
  };
  std::optional<Approach> approach(const mapping::Costmap& map, const mapping::Frontier& f) const;
  /// kRetryArea in cells of map.
  static int retry_growth_cells(const mapping::Costmap& map);
  void drop_target(bool blacklist);
  bool select_target(const mapping::Costmap& map, const Eigen::Vector2i& robot, const Pose2& pose);

  Config config_;
  FrontierConfig params_;
  mapping::FrontierFinder finder_;
  GoalDriver driver_;
  std::optional<Target> target_;
  std::optional<Target> released_;  ///< the target let go this step as explored, if any
  std::vector<Eigen::Vector2i> path_;
  std::vector<Eigen::Vector2i> blacklist_;
  bool search_ = false;  ///< frontier-search: the frontiers of the searched area
  bool done_ = false;
  int look_turns_left_ = 0;         ///< turns left of a look around, with nothing to pursue
  int known_at_retry_ = -1;         ///< the map's known cells at the last retry (-1: none yet)
  static constexpr int kLooks = 6;  ///< L60 turns: a full circle
  /// m^2 of newly known map that makes the frontiers given up on worth trying again.
  static constexpr double kRetryArea = 0.25;
  /// m: how far from a cluster the robot may stop when it cannot reach the cluster itself.
  static constexpr double kApproachRadius = 1.0;
};

}  // namespace sar::agents
