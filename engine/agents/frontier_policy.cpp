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

/// The six turns of the RL agent's action set (docs/architecture.md §6), by angle.
constexpr std::array<std::pair<double, sim::Action>, 6> kTurns = {{
    {-kPi / 3, sim::Action::R60},
    {-kPi / 6, sim::Action::R30},
    {-kPi / 12, sim::Action::R15},
    {kPi / 12, sim::Action::L15},
    {kPi / 6, sim::Action::L30},
    {kPi / 3, sim::Action::L60},
}};

/// The turn whose angle is nearest to `angle`.
sim::Action nearest_turn(double angle) {
  auto best = kTurns[0];
  for (const auto& t : kTurns)
    if (std::abs(t.first - angle) < std::abs(best.first - angle)) best = t;
  return best.second;
}

Eigen::Vector2d direction(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }

}  // namespace

FrontierPolicy::FrontierPolicy(const Config& config, bool search)
    : config_(config),
      params_(config.frontier),
      finder_(mapping::FrontierParams{config.frontier.min_cluster_size,
                                      config.robot.radius + config.frontier.inflation_margin +
                                          config.frontier.clearance_distance}),
      search_(search) {}

void FrontierPolicy::reset_episode() {
  if (planner_) planner_->reset();
  target_.reset();
  path_.clear();
  blacklist_.clear();
  commit_forward_ = false;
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
  commit_forward_ = false;
}

std::optional<Path> FrontierPolicy::pursue(const Costmap& map, const Eigen::Vector2i& robot,
                                           const Pose2& pose) {
  // Each failed try blacklists a target, so this ends within one try per frontier.
  std::optional<Path> path;
  while (!path) {
    if (!target_ && !select_target(map, robot, pose)) break;
    path = planner_->plan(map, robot, target_->goal);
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
  planner_->sweep(map, robot);
  const double res = map.resolution();
  // Two passes: the clusters whose own goal the robot can reach; only when none is left, those
  // it can only approach (a strip of free cells seen through a door, too thin to drive on) by
  // the reachable cell nearest them. Where a reachable frontier exists the choice is Yamauchi's.
  for (const bool approaching : {false, true}) {
    double best_far = kInf, best_near = kInf;
    std::optional<Approach> far, near;
    for (const mapping::Frontier& f : finder_.frontiers()) {
      const bool reachable = f.has_goal && std::isfinite(planner_->cost_to(f.goal));
      std::optional<Approach> goal;
      if (!approaching && reachable) goal = Approach{f.goal, f.goal};
      if (approaching && !reachable) goal = approach(map, f);
      if (!goal || blacklisted(goal->goal)) continue;  // not reachable now; maybe later
      const double score = planner_->cost_to(goal->goal) - params_.size_weight * f.size * res;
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
    commit_forward_ = false;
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
        const double cost = planner_->cost_to(cell);
        if (!std::isfinite(cost) || !planner_->traversable(map, cell.x(), cell.y())) continue;
        if (d2 < best_d2 || cost < best_cost) {
          best = Approach{cell, c};
          best_d2 = d2;
          best_cost = cost;
        }
      }
  }
  return best;
}

void FrontierPolicy::mark_bumps(const Pose2& pose, const sim::Bumps& bumps) {
  const double reach = config_.robot.radius + 0.5 * config_.mapping.resolution;
  const std::pair<bool, double> arcs[3] = {
      {bumps.left, kPi / 3}, {bumps.front, 0.0}, {bumps.right, -kPi / 3}};
  for (const auto& [pressed, angle] : arcs) {
    if (!pressed) continue;
    const Eigen::Vector2d p = pose.position() + reach * direction(pose.yaw + angle);
    if (const auto c = planner_->geometry().world_to_cell(p))
      planner_->add_obstacle(c->x(), c->y());
  }
}

bool FrontierPolicy::forward_clear(const Costmap& map, const Pose2& pose, double yaw) const {
  const Eigen::Vector2d from = pose.position();
  const auto cell = map.world_to_cell(from);
  // Inside the inflated zone (after a bump) a move that gets no nearer to an obstacle is allowed.
  const double here = cell ? planner_->clearance(cell->x(), cell->y()) : 0.0;
  const double need = std::min(planner_->inflated_radius(), here - map.resolution());
  return planner_->segment_clear(map, from, from + config_.sim.forward_distance * direction(yaw),
                                 need, true);
}

sim::Action FrontierPolicy::steer(const Costmap& map, const Pose2& pose) {
  const Eigen::Vector2d pos = pose.position();
  if (commit_forward_) {
    commit_forward_ = false;
    if (forward_clear(map, pose, pose.yaw)) return sim::Action::Forward;
  }
  // The waypoint: the farthest path cell within the lookahead seen along a clear, known line.
  const auto cell = map.world_to_cell(pos);
  const double here = cell ? planner_->clearance(cell->x(), cell->y()) : 0.0;
  const double need = std::min(planner_->inflated_radius(), here - map.resolution());
  Eigen::Vector2d waypoint = map.cell_to_world(path_.back().x(), path_.back().y());
  double arc = 0.0;
  bool found = false;
  for (std::size_t k = 1; k < path_.size(); ++k) {
    arc += map.resolution() * (path_[k] - path_[k - 1]).cast<double>().norm();
    if (arc > params_.lookahead && found) break;
    const Eigen::Vector2d p = map.cell_to_world(path_[k].x(), path_[k].y());
    if (!found || planner_->segment_clear(map, pos, p, need, false)) {
      waypoint = p;
      found = true;
    }
  }
  const Eigen::Vector2d to = waypoint - pos;
  const double error = wrap_angle(std::atan2(to.y(), to.x()) - pose.yaw);
  if (std::abs(error) > params_.heading_tolerance) return nearest_turn(error);
  if (forward_clear(map, pose, pose.yaw)) return sim::Action::Forward;
  // Aligned, but forward would run into the inflated zone (the path bends just ahead): the turn
  // nearest the waypoint after which forward is clear, then forward.
  auto turns = kTurns;
  std::sort(turns.begin(), turns.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.first - error) < std::abs(b.first - error);
  });
  for (const auto& [angle, action] : turns) {
    if (forward_clear(map, pose, pose.yaw + angle)) {
      commit_forward_ = true;
      return action;
    }
  }
  return error >= 0.0 ? sim::Action::L60 : sim::Action::R60;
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
  if (!planner_ || !(planner_->geometry() == map.geometry())) {
    const FrontierConfig& f = params_;
    planner_.emplace(map.geometry(),
                     mapping::PlannerParams{config_.robot.radius, f.inflation_margin,
                                            f.clearance_distance, f.clearance_cost});
  }
  PathPlanner& planner = *planner_;
  const Pose2& pose = input.obs.pose;
  Choice choice;
  choice.q = kNaN;
  choice.victim_output = kNaN;
  path_.clear();

  if (input.obs.bumps.any()) {
    mark_bumps(pose, input.obs.bumps);
    if (target_) ++target_->bumps;
    commit_forward_ = false;
  }
  planner.remember_obstacles(map);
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
    choice.action = steer(map, pose);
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
