#include "engine/agents/frontier_policy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/core/error.h"

namespace sar::agents {
namespace {

using mapping::Costmap;
using mapping::Path;
using mapping::PathPlanner;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kArrived = 0.25;   // m of path left: the robot stands on the goal
constexpr double kProgress = 0.05;  // m: a path this much shorter than at the last step is progress

}  // namespace

FrontierPolicy::FrontierPolicy(const Config& config, bool search)
    : config_(config),
      params_(config.frontier),
      finder_(mapping::FrontierParams{config.frontier.min_cluster_size,
                                      config.robot.radius + config.frontier.inflation_margin +
                                          config.frontier.clearance_distance}),
      driver_(config),
      search_(search) {}

void FrontierPolicy::reset_episode() {
  driver_.reset();
  target_.reset();
  path_.clear();
  blacklist_.clear();
  done_ = false;
  look_turns_left_ = 0;
  known_at_retry_ = -1;
  released_.reset();
}

bool FrontierPolicy::blacklisted(const Eigen::Vector2i& goal) const {
  const double r = params_.blacklist_radius / config_.mapping.resolution;
  for (const Eigen::Vector2i& b : blacklist_)
    if ((b - goal).cast<double>().norm() <= r) return true;
  return false;
}

void FrontierPolicy::drop_target(bool blacklist) {
  if (target_ && blacklist) blacklist_.push_back(target_->goal);
  target_.reset();
  driver_.release();
}

std::optional<Path> FrontierPolicy::pursue(const Costmap& map, const Eigen::Vector2i& robot,
                                           const Pose2& pose) {
  // Each failed try blacklists a target, so this ends within one try per frontier.
  std::optional<Path> path;
  while (!path) {
    if (!target_ && !select_target(map, robot, pose)) break;
    path = driver_.planner().plan(map, robot, target_->goal);
    if (!path || path->length < kArrived) {
      drop_target(true);  // unreachable, or reached and still a frontier
      path.reset();
      continue;
    }
    if (path->cost < target_->last_cost - kProgress) {
      target_->stalled = 0;
    } else if (++target_->stalled >= params_.no_progress_steps) {
      drop_target(true);
      path.reset();
      continue;
    }
    target_->last_cost = path->cost;
  }
  return path;
}

int FrontierPolicy::retry_growth_cells(const Costmap& map) {
  return static_cast<int>(std::ceil(kRetryArea / (map.resolution() * map.resolution())));
}

bool FrontierPolicy::select_target(const Costmap& map, const Eigen::Vector2i& robot,
                                   const Pose2& pose) {
  mapping::PathPlanner& planner = driver_.planner();
  planner.sweep(map, robot);
  const double res = map.resolution();
  // Two passes: the clusters whose own goal the robot can reach; only when none is left, those
  // it can only approach (a strip of free cells seen through a door, too thin to drive on) by
  // the reachable cell nearest them. Where a reachable frontier exists the choice is Yamauchi's.
  for (const bool approaching : {false, true}) {
    double best_far = kInf, best_near = kInf;
    std::optional<Approach> far, near;
    for (const mapping::Frontier& f : finder_.frontiers()) {
      const bool reachable = f.has_goal && std::isfinite(planner.cost_to(f.goal));
      std::optional<Approach> goal;
      if (!approaching && reachable) goal = Approach{f.goal, f.goal};
      if (approaching && !reachable) goal = approach(map, f);
      if (!goal || blacklisted(goal->goal)) continue;  // not reachable now; maybe later
      const double score = planner.cost_to(goal->goal) - params_.size_weight * f.size * res;
      const Eigen::Vector2d at = map.cell_to_world(goal->goal.x(), goal->goal.y());
      const bool is_near = (at - pose.position()).norm() < kMinGoalDistance;
      double& best = is_near ? best_near : best_far;
      if (score < best) {
        best = score;
        (is_near ? near : far) = *goal;
      }
    }
    if (!far && !near) continue;
    const Approach& chosen = far ? *far : *near;
    target_ = Target{chosen.goal, chosen.aim, kInf, 0, 0};
    // The same goal as the target just let go (a goal that is no frontier cell itself, found
    // near a cluster none of whose cells is traversable, is let go at every step): its progress
    // goes on counting, so that turning in place towards it for no_progress_steps blacklists it.
    if (released_ && released_->goal == chosen.goal) {
      target_->last_cost = released_->last_cost;
      target_->stalled = released_->stalled;
    }
    driver_.release();
    return true;
  }
  return false;
}

std::optional<FrontierPolicy::Approach> FrontierPolicy::approach(const Costmap& map,
                                                                 const mapping::Frontier& f) const {
  const mapping::GridGeometry& g = map.geometry();
  const int r = static_cast<int>(std::ceil(kApproachRadius / g.resolution));
  std::optional<Approach> best;
  int best_d2 = r * r + 1;
  double best_cost = kInf;
  const std::vector<Eigen::Vector2i>& cells = finder_.cells();
  for (int i = f.first; i < f.first + f.size; ++i) {
    const Eigen::Vector2i c = cells[static_cast<std::size_t>(i)];
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int d2 = dx * dx + dy * dy;
        if (d2 > best_d2 || !g.contains(c.x() + dx, c.y() + dy)) continue;
        const Eigen::Vector2i cell(c.x() + dx, c.y() + dy);
        const double cost = driver_.planner().cost_to(cell);
        if (!std::isfinite(cost) || !driver_.planner().traversable(map, cell.x(), cell.y()))
          continue;
        if (d2 < best_d2 || cost < best_cost) {
          best = Approach{cell, c};
          best_d2 = d2;
          best_cost = cost;
        }
      }
  }
  return best;
}

Choice FrontierPolicy::choose(const PolicyInput& input, std::mt19937_64& /*rng*/) {
  if (!input.costmap)
    throw LogicError("frontier policy: the episode gave it no costmap (PolicyInput::costmap)");
  const Costmap& map = *input.costmap;
  if (search_ && !input.searched)
    throw LogicError("frontier-search policy: the episode gave it no searched area");
  // Where the frontiers are: the map's, or the searched area's (same geometry).
  const Costmap& seen = search_ ? *input.searched : map;
  if (!(seen.geometry() == map.geometry()))
    throw LogicError("frontier-search policy: the searched area is not on the map's grid");
  const Pose2& pose = input.obs.pose;
  Choice choice;
  choice.q = kNaN;
  choice.victim_output = kNaN;
  path_.clear();

  if (driver_.prepare(map, input.obs) && target_) ++target_->bumps;
  PathPlanner& planner = driver_.planner();
  const auto robot = map.world_to_cell(pose.position());
  if (!robot) throw LogicError("frontier policy: the robot is off the map");
  finder_.find(seen, [&](int x, int y) { return planner.traversable(map, x, y); });

  released_.reset();
  if (target_) {
    if (!finder_.frontier_near(target_->aim, params_.target_radius)) {
      released_ = target_;
      drop_target(false);  // explored
    } else if (target_->bumps >= params_.bump_limit)
      drop_target(true);
  }
  std::optional<Path> path = pursue(map, *robot, pose);
  if (!path && !finder_.frontiers().empty() && look_turns_left_ == 0 &&
      (known_at_retry_ < 0 || seen.known_cells() >= known_at_retry_ + retry_growth_cells(map))) {
    // Frontiers are left but none can be pursued, and the map has grown since they were last
    // given up on: what failed then (a goal reached that is still a frontier, no progress, a
    // bump) may not fail now. Every one is tried again; if none can be, the robot looks around.
    known_at_retry_ = seen.known_cells();
    blacklist_.clear();
    path = pursue(map, *robot, pose);
    if (!path) look_turns_left_ = kLooks;
  }
  if (path) {
    look_turns_left_ = 0;
    path_ = std::move(path->cells);
    choice.action = driver_.steer(map, pose, path_);
  } else {
    // A look around (a full turn in place) before giving up; done only when no frontier is
    // left, or when the last look and retry found none to pursue and the map no longer grows.
    if (look_turns_left_ > 0)
      --look_turns_left_;
    else
      done_ = true;
    choice.action = sim::Action::L60;
  }
  choice.output = static_cast<int>(choice.action);  // Forward, R60 ... L60 are outputs 0-6
  return choice;
}

}  // namespace sar::agents
